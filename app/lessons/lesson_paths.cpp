#include "lessons/lesson_paths.h"

#include "core/mesh.h"
#include "core/message_text.h"
#include "core/params.h"

#include <algorithm>
#include <system_error>

namespace shadelab {

namespace fs = std::filesystem;

fs::path lesson_folder(const fs::path& lesson_file) {
    const fs::path folder = lesson_file.parent_path();
    return folder.empty() ? fs::path(".") : folder;
}

// Whether inner is folder itself or lies below it (both canonical).
static bool is_inside(const fs::path& folder, const fs::path& inner) {
    return std::mismatch(folder.begin(), folder.end(), inner.begin(), inner.end()).first == folder.end();
}

std::optional<std::string> lesson_file_problem(const fs::path& lesson_file, const fs::path& path,
                                               const std::string& kind, const std::string& expected) {
    if (path.has_root_path()) return "is an absolute path (" + kind + " paths are relative to the lesson's folder)";
    std::error_code error;
    const fs::path folder = fs::weakly_canonical(lesson_folder(lesson_file), error);
    const fs::path target = error ? fs::path() : fs::weakly_canonical(folder / path, error);
    if (error) return "cannot be resolved: " + error.message();
    if (!is_inside(folder, target))
        return "leaves the lesson's folder (" + kind + " paths must stay inside the folder of the lesson file)";
    if (!fs::exists(target, error)) return "does not exist (" + kind + " paths are relative to the lesson's folder)";
    if (!fs::is_regular_file(target, error)) return "is not a file (expected " + expected + ")";
    return std::nullopt;
}

std::optional<std::string> check_lesson_mesh(const fs::path& lesson_file, const std::string& mesh) {
    if (is_builtin_mesh(mesh)) return std::nullopt;
    const std::string named = "mesh " + in_quotes(mesh);
    if (fs::path(mesh).extension() != ".obj")
        return named + " is not accepted (expected " + find_param("mesh")->accepted() + ")";
    if (auto problem = lesson_file_problem(lesson_file, mesh, "OBJ", "an .obj file")) return named + " " + *problem;
    return std::nullopt;
}

std::string resolve_lesson_mesh(const fs::path& lesson_file, const std::string& mesh) {
    if (is_builtin_mesh(mesh)) return mesh;
    return (lesson_folder(lesson_file) / mesh).string();
}

}  // namespace shadelab
