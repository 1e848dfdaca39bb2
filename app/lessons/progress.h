// Per-user progress through the lessons: for each lesson (keyed by its file's canonical path) the
// step the student reached and the steps whose checks were passed, kept in
// $XDG_DATA_HOME/shadelab/progress.toml. The file and its format: lessons/FORMAT.md, "Progress".
// Every save replaces it atomically (atomic_file.h), so a crash or a full disk never loses or
// corrupts it; load and save first remove the temporary files of killed saves. A missing file is
// empty progress; a corrupt or unreadable one is reported in one line and treated as empty.
#pragma once
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace shadelab {

struct LessonProgress {
    std::size_t step_reached = 0;
    std::set<std::size_t> passed_checks;  // indices of the steps whose check was passed
    bool operator==(const LessonProgress&) const = default;
};

struct Progress {
    std::map<std::string, LessonProgress> lessons;  // key: lesson_key(lesson file)
    bool operator==(const Progress&) const = default;
};

// The canonical absolute path of a lesson file (as far as it exists), so one lesson has one key
// however it was named on the command line.
std::string lesson_key(const std::filesystem::path& lesson_file);

// xdg_data_home/shadelab/progress.toml, or home/.local/share/shadelab/progress.toml where
// xdg_data_home is empty or relative (as the XDG spec says); nullopt where home is empty too.
std::optional<std::filesystem::path> progress_file(std::string_view xdg_data_home, std::string_view home);
// The same from $XDG_DATA_HOME and $HOME.
std::optional<std::filesystem::path> default_progress_file();

struct ProgressLoadResult {
    Progress progress;                   // empty when the file is missing or has a problem
    std::optional<std::string> problem;  // one line, "FILE[:LINE:COLUMN]: ... (ignoring it)"
};

ProgressLoadResult load_progress(const std::filesystem::path& file);

// Creates the folder if needed; nullopt on success, else one line saying what failed (the old
// file is then intact).
std::optional<std::string> save_progress(const Progress& progress, const std::filesystem::path& file);

}  // namespace shadelab
