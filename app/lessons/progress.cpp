#include "lessons/progress.h"

#include "core/atomic_file.h"
#include "core/read_file.h"

#include <toml++/toml.h>

#include <cstdlib>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kVersion = 1;

// A problem in an otherwise well-formed TOML file, at the node it concerns.
struct Corrupt {
    const toml::node* at;
    std::string what;
};

std::optional<std::size_t> index_value(const toml::node* node) {
    const auto* integer = node ? node->as_integer() : nullptr;
    if (!integer || integer->get() < 0) return std::nullopt;
    return static_cast<std::size_t>(integer->get());
}

std::optional<Corrupt> read_lesson(const toml::table& table, Progress& progress) {
    const auto* path = table.get_as<std::string>("path");
    if (!path || path->get().empty()) return Corrupt{&table, "a [[lesson]] without a path"};
    const auto step = index_value(table.get("step_reached"));
    if (!step) return Corrupt{&table, "step_reached is not an index (an integer >= 0)"};
    LessonProgress lesson{*step, {}};
    if (const toml::node* passed = table.get("passed_checks")) {
        const auto* list = passed->as_array();
        if (!list) return Corrupt{passed, "passed_checks is not a list"};
        for (const toml::node& element : *list) {
            const auto index = index_value(&element);
            if (!index) return Corrupt{&element, "passed_checks holds something other than an index"};
            lesson.passed_checks.insert(*index);
        }
    }
    progress.lessons[path->get()] = std::move(lesson);
    return std::nullopt;
}

std::optional<Corrupt> read_progress(const toml::table& root, Progress& progress) {
    const auto* version = root.get_as<std::int64_t>("version");
    if (!version || version->get() != kVersion)
        return Corrupt{version ? static_cast<const toml::node*>(version) : &root,
                       "expected version = " + std::to_string(kVersion)};
    const toml::node* lessons = root.get("lesson");
    if (!lessons) return std::nullopt;
    const auto* list = lessons->as_array();
    if (!list || !list->is_array_of_tables()) return Corrupt{lessons, "lesson is not a list of [[lesson]] tables"};
    for (const toml::node& lesson : *list)
        if (auto corrupt = read_lesson(*lesson.as_table(), progress)) return corrupt;
    return std::nullopt;
}

std::string at(const std::string& name, const toml::source_region& region) {
    return name + ":" + std::to_string(region.begin.line) + ":" + std::to_string(region.begin.column);
}

}  // namespace

std::string lesson_key(const fs::path& lesson_file) {
    std::error_code error;
    const fs::path path = fs::absolute(lesson_file, error);
    if (error) return lesson_file.lexically_normal().string();
    const fs::path canonical = fs::weakly_canonical(path, error);
    return (error ? path.lexically_normal() : canonical).string();
}

std::optional<fs::path> progress_file(std::string_view xdg_data_home, std::string_view home) {
    const fs::path xdg(xdg_data_home);
    if (xdg.is_absolute()) return xdg / "shadelab" / "progress.toml";
    if (home.empty()) return std::nullopt;
    return fs::path(home) / ".local" / "share" / "shadelab" / "progress.toml";
}

std::optional<fs::path> default_progress_file() {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    const char* home = std::getenv("HOME");
    return progress_file(xdg ? xdg : "", home ? home : "");
}

ProgressLoadResult load_progress(const fs::path& file) {
    remove_stale_temporaries(file);
    const std::string name = file.string();
    const std::string ignoring = " (ignoring it: progress starts afresh)";
    std::error_code error;
    const auto status = fs::status(file, error);
    if (status.type() == fs::file_type::not_found) return {};
    if (error) return {{}, name + ": cannot read progress: " + error.message() + ignoring};
    if (status.type() != fs::file_type::regular) return {{}, name + ": cannot read progress: not a file" + ignoring};
    std::string unreadable;
    const std::optional<std::string> text = read_whole_file(file, "a progress file", unreadable);
    if (!text) return {{}, unreadable + ignoring};

    ProgressLoadResult result;
    try {
        const toml::table root = toml::parse(*text, std::string_view(name));
        if (auto corrupt = read_progress(root, result.progress))
            return {{}, at(name, corrupt->at->source()) + ": progress file is corrupt: " + corrupt->what + ignoring};
    } catch (const toml::parse_error& e) {
        return {{}, at(name, e.source()) + ": progress file is corrupt: " + std::string(e.description()) + ignoring};
    }
    return result;
}

std::optional<std::string> save_progress(const Progress& progress, const fs::path& file) {
    std::error_code error;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), error);
    if (error) return file.parent_path().string() + ": cannot create the folder: " + error.message();

    toml::array lessons;
    for (const auto& [path, lesson] : progress.lessons) {
        toml::array passed;
        for (std::size_t step : lesson.passed_checks) passed.push_back(static_cast<std::int64_t>(step));
        lessons.push_back(toml::table{{"path", path},
                                      {"step_reached", static_cast<std::int64_t>(lesson.step_reached)},
                                      {"passed_checks", std::move(passed)}});
    }
    toml::table root{{"version", kVersion}};
    if (!lessons.empty()) root.insert("lesson", std::move(lessons));
    std::ostringstream text;
    text << "# ShadeLab's lesson progress, rewritten on every save. Steps count from 0.\n" << root << "\n";
    return write_file_atomically(file, text.str());
}

}  // namespace shadelab
