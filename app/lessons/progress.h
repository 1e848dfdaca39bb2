// Per-user progress through the lessons: for each lesson (keyed by its file's canonical path) the
// step the student reached and the steps whose checks were passed, kept in
// $XDG_DATA_HOME/shadelab/progress.toml. The file and its format: lessons/FORMAT.md, "Progress".
// Every save replaces it atomically (atomic_file.h), so a crash or a full disk never loses or
// corrupts it; load and save first remove the temporary files of killed saves. A missing file is
// empty progress. A file with a problem is never silently lost: every valid [[lesson]] entry is
// kept and only a bad one dropped (a file that is not progress at all keeps nothing), the file as
// it was is kept beside it as progress.toml.bad-DATE, and a notice says so.
#pragma once
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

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
    Progress progress;                            // every valid entry of the file
    std::vector<std::string> problems;            // "FILE[:LINE:COLUMN]: ..." for each entry dropped, or for the file
    bool file_unusable = false;                   // the problem is the file as a whole: nothing in it was kept
    std::optional<std::filesystem::path> backup;  // where the file as it was is kept, after a problem
    // false after a problem when no copy could be kept: a save would then lose what was dropped.
    bool may_save = true;
    std::optional<std::string> notice;  // for the student: what was dropped, what kept, where the copy is
};

// The entries and problems of a progress file's text (no backup, no notice); never throws.
ProgressLoadResult read_progress_text(std::string_view text, const std::string& file_name);

// The progress in file. After a problem the file is copied to file.bad-YYYYMMDD-HHMMSS (local
// time; one that cannot be read at all is renamed there instead), so the next save, which writes
// only the valid entries, loses nothing.
ProgressLoadResult load_progress(const std::filesystem::path& file);

// The file's text for progress (read_progress_text reads it back exactly).
std::string progress_text(const Progress& progress);

// Creates the folder if needed; nullopt on success, else one line saying what failed (the old
// file is then intact).
std::optional<std::string> save_progress(const Progress& progress, const std::filesystem::path& file);

}  // namespace shadelab
