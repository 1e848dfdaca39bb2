#include "ui/file_actions.h"

#include "core/atomic_file.h"
#include "core/params.h"
#include "core/read_file.h"
#include "core/recent_files.h"
#include "lessons/lesson_parser.h"
#include "lessons/step_writer.h"

#include <algorithm>

namespace shadelab {

namespace {

void report(FileSettings& files, std::string message, bool failed) {
    files.message = std::move(message);
    files.failed = failed;
}

// The first problem, and how many more there are.
std::string first_of(const std::vector<std::string>& problems) {
    const std::size_t more = problems.size() - 1;
    return problems.front() + (more > 0 ? " (and " + std::to_string(more) + " more)" : "");
}

}  // namespace

void load_recent_files(const std::filesystem::path& list_file, FileSettings& files) {
    RecentFiles read = read_recent_files(list_file);
    files.recent_list = list_file;
    files.recent = std::move(read.files);
    if (read.error) report(files, *read.error, true);
}

void remember_recent_file(const std::filesystem::path& path, FileSettings& files) {
    files.recent = with_recent(files.recent, path);
    if (files.recent_list.empty()) return;
    if (auto error = write_recent_files(files.recent_list, files.recent)) report(files, *error, true);
}

void save_state_file(const LabState& state, const std::filesystem::path& path, FileSettings& files) {
    if (auto error = write_file_atomically(path, format_state(state))) return report(files, *error, true);
    report(files, "Saved " + path.string(), false);
    remember_recent_file(path, files);
}

void open_state_file(LabState& state, const std::filesystem::path& path, FileSettings& files) {
    std::string error;
    const auto text = read_input_file(path, kStateFile, error);
    if (!text) return report(files, error, true);
    LabState opened;
    std::vector<std::string> problems = apply_state_text(opened, *text, path.string());
    if (problems.empty())
        for (const std::string& p : validate(opened)) problems.push_back(path.string() + ": " + p);
    if (!problems.empty()) return report(files, first_of(problems), true);
    state = opened;
    report(files, "Opened " + path.string(), false);
    remember_recent_file(path, files);
}

void open_file(const std::filesystem::path& file, LabState& state, FileSettings& files,
               const std::function<void(Lesson)>& open_lesson) {
    if (file.extension() == ".obj") {
        state.mesh = file.string();  // the view loads it, and says so in the panel if it cannot
        report(files, "Opened " + file.string() + " as the mesh", false);
        return remember_recent_file(file, files);
    }
    if (file.extension() != ".toml") return open_state_file(state, file, files);
    LessonLoadResult loaded = load_lesson(file);
    if (!loaded.lesson) return report(files, first_of(loaded.errors), true);
    open_lesson(std::move(*loaded.lesson));
    report(files, "Opened the lesson " + file.string(), false);
    remember_recent_file(file, files);
}

std::vector<std::filesystem::path> obj_files_beside(const std::filesystem::path& lesson_file) {
    namespace fs = std::filesystem;
    std::vector<fs::path> found;
    std::error_code error;
    const fs::path folder = lesson_file.parent_path().empty() ? fs::path(".") : lesson_file.parent_path();
    const auto options = fs::directory_options::skip_permission_denied;
    for (auto it = fs::recursive_directory_iterator(folder, options, error);
         !error && it != fs::recursive_directory_iterator() && found.size() < kMaxListedModels; it.increment(error)) {
        if (it.depth() >= 1) it.disable_recursion_pending();  // the folder and the folders in it
        if (it->path().extension() == ".obj" && it->is_regular_file(error)) found.push_back(it->path());
    }
    std::sort(found.begin(), found.end());
    return found;
}

void append_view_to_lesson(const LabState& state, const std::vector<std::string>& highlight,
                           const std::vector<std::string>& code_highlight, const std::filesystem::path& lesson_file,
                           FileSettings& files) {
    std::string error;
    const auto text = read_input_file(lesson_file, kLessonFile, error);
    if (!text) return report(files, error, true);
    const std::string appended = *text + (text->empty() || text->back() == '\n' ? "\n" : "\n\n") +
                                 lesson_step_toml(state, highlight, code_highlight, lesson_file);
    const LessonLoadResult check = parse_lesson(appended, lesson_file);
    if (!check.lesson) return report(files, "Not appended: the lesson would not load: " + first_of(check.errors), true);
    if (auto written = write_file_atomically(lesson_file, appended)) return report(files, *written, true);
    report(files,
           "Appended the view as step " + std::to_string(check.lesson->steps.size()) + " to " + lesson_file.string(),
           false);
    files.show_last_step = true;
}

}  // namespace shadelab
