// Where the files a lesson names (OBJ meshes, a handout's images) may be: relative to the lesson
// file's folder and inside it. A path that is absolute, climbs out with "..", or reaches outside
// through a symlink is refused, so a lesson can only show files shipped with it.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

namespace shadelab {

// The folder a lesson's relative paths start from ("." for a bare file name).
std::filesystem::path lesson_folder(const std::filesystem::path& lesson_file);

// nullopt when path names a regular file inside the lesson's folder; else why not, to follow the
// path's name in a message: "leaves the lesson's folder (KIND paths must stay inside the folder of
// the lesson file)", "is not a file (expected EXPECTED)", ...
std::optional<std::string> lesson_file_problem(const std::filesystem::path& lesson_file,
                                               const std::filesystem::path& path, const std::string& kind,
                                               const std::string& expected);

// For a mesh value of a lesson's state: nullopt for a built-in shape or an existing .obj file inside
// the lesson's folder, else what is wrong, e.g. "mesh '../x.obj' leaves the lesson's folder (...)".
std::optional<std::string> check_lesson_mesh(const std::filesystem::path& lesson_file, const std::string& mesh);

// The mesh value to put into the state: built-in shapes as they are, OBJ paths joined to the
// lesson's folder (not normalised, so the file system resolves it as check_lesson_mesh did).
std::string resolve_lesson_mesh(const std::filesystem::path& lesson_file, const std::string& mesh);

}  // namespace shadelab
