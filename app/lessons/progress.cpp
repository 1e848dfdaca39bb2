#include "lessons/progress.h"

#include "core/atomic_file.h"
#include "core/message_text.h"
#include "core/read_file.h"
#include "core/xdg_paths.h"
#include "lessons/toml_input.h"

#include <ctime>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kVersion = 1;

std::optional<std::size_t> index_value(const toml::node* node) {
    const auto* integer = node ? node->as_integer() : nullptr;
    if (!integer || integer->get() < 0) return std::nullopt;
    return static_cast<std::size_t>(integer->get());
}

std::string at(const std::string& name, const toml::source_position& position) {
    return name + ":" + std::to_string(position.line) + ":" + std::to_string(position.column);
}

// Reads one [[lesson]] entry into progress; else what is wrong with it, and where.
class EntryReader {
public:
    EntryReader(const std::string& name, Progress& progress) : name_(name), progress_(progress) {}

    std::optional<std::string> read(const toml::table& table) {
        const auto* path = table.get_as<std::string>("path");
        if (!path || path->get().empty()) return problem(table, "a [[lesson]] without a path");
        if (progress_.lessons.count(path->get()))
            return problem(table, "a second [[lesson]] for " + in_quotes(path->get()));
        const auto step = index_value(table.get("step_reached"));
        if (!step) return problem(table, "step_reached is not an index (an integer >= 0)");
        LessonProgress lesson{*step, {}};
        if (const toml::node* passed = table.get("passed_checks")) {
            const auto* list = passed->as_array();
            if (!list) return problem(*passed, "passed_checks is not a list");
            for (const toml::node& element : *list) {
                const auto index = index_value(&element);
                if (!index) return problem(element, "passed_checks holds something other than an index");
                lesson.passed_checks.insert(*index);
            }
        }
        progress_.lessons[path->get()] = std::move(lesson);
        return std::nullopt;
    }

    std::string problem(const toml::node& node, const std::string& what) const {
        return at(name_, node.source().begin) + ": " + what;
    }

private:
    const std::string& name_;
    Progress& progress_;
};

std::string backup_name(const fs::path& file) {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    ::localtime_r(&now, &local);
    char date[32];
    std::strftime(date, sizeof date, "%Y%m%d-%H%M%S", &local);
    return file.string() + ".bad-" + date;
}

// Keeps the file as it was beside it: a copy of text, or the file itself moved aside when it could
// not be read. nullopt when that failed too (reason says why).
std::optional<fs::path> keep_aside(const fs::path& file, const std::optional<std::string>& text, std::string& reason) {
    const fs::path backup = backup_name(file);
    if (text) {
        if (auto error = write_file_atomically(backup, *text)) {
            reason = *error;
            return std::nullopt;
        }
        return backup;
    }
    std::error_code error;
    if (fs::symlink_status(file, error).type() != fs::file_type::regular) {
        reason = "it is not a regular file";
        return std::nullopt;
    }
    fs::rename(file, backup, error);
    if (error) {
        reason = "cannot move it aside: " + error.message();
        return std::nullopt;
    }
    return backup;
}

std::string notice_for(const ProgressLoadResult& result, const std::string& backup_problem) {
    const std::size_t dropped = result.problems.size();
    std::string notice = result.file_unusable
                             ? "Your saved progress could not be used (" + result.problems.front() +
                                   "), so it starts afresh."
                             : std::to_string(dropped) + " of the lessons in your saved progress " +
                                   (dropped == 1 ? "was" : "were") + " dropped (" + result.problems.front() +
                                   (dropped > 1 ? "; ..." : "") + "); the other " +
                                   std::to_string(result.progress.lessons.size()) + " are kept.";
    if (result.backup)
        return notice + " The file as it was is kept as " + escape_controls(result.backup->string()) + ".";
    return notice + " No copy of the file could be kept (" + backup_problem +
           "), so nothing is saved in this session, to lose nothing more.";
}

}  // namespace

ProgressLoadResult read_progress_text(std::string_view text, const std::string& file_name) {
    const std::string name = escape_controls(file_name);
    ProgressLoadResult result;
    const auto whole_file = [&](const toml::source_position& where, const std::string& what) {
        result.problems = {at(name, where) + ": " + what};
        result.file_unusable = true;
        return result;
    };
    TomlParse parsed = parse_toml(text, file_name, kProgressFile);
    if (!parsed.table) return whole_file(parsed.at, "not a progress file: " + parsed.error);
    const toml::table& root = *parsed.table;
    const auto* version = root.get_as<std::int64_t>("version");
    if (!version || version->get() != kVersion)
        return whole_file((version ? static_cast<const toml::node&>(*version) : root).source().begin,
                          "expected version = " + std::to_string(kVersion));
    const toml::node* lessons = root.get("lesson");
    if (!lessons) return result;
    const auto* list = lessons->as_array();
    if (!list || !list->is_array_of_tables())
        return whole_file(lessons->source().begin, "lesson is not a list of [[lesson]] tables");
    EntryReader reader(name, result.progress);
    for (const toml::node& lesson : *list)
        if (auto problem = reader.read(*lesson.as_table())) result.problems.push_back(*problem + " (entry dropped)");
    return result;
}

std::string lesson_key(const fs::path& lesson_file) {
    std::error_code error;
    const fs::path path = fs::absolute(lesson_file, error);
    if (error) return lesson_file.lexically_normal().string();
    const fs::path canonical = fs::weakly_canonical(path, error);
    return (error ? path.lexically_normal() : canonical).string();
}

std::optional<fs::path> progress_file(std::string_view xdg_data_home, std::string_view home) {
    return xdg_file(xdg_data_home, home, ".local/share", "progress.toml");
}

std::optional<fs::path> default_progress_file() {
    return xdg_file_from_environment("XDG_DATA_HOME", ".local/share", "progress.toml");
}

ProgressLoadResult load_progress(const fs::path& file) {
    remove_stale_temporaries(file);
    std::error_code error;
    if (!fs::exists(file, error) && !error) return {};
    std::string unreadable;
    const std::optional<std::string> text = read_input_file(file, kProgressFile, unreadable);
    ProgressLoadResult result;
    if (text) {
        result = read_progress_text(*text, file.string());
    } else {
        result.problems = {unreadable};
        result.file_unusable = true;
    }
    if (result.problems.empty()) return result;
    std::string backup_problem;
    result.backup = keep_aside(file, text, backup_problem);
    result.may_save = result.backup.has_value();
    result.notice = notice_for(result, backup_problem);
    return result;
}

std::string progress_text(const Progress& progress) {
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
    return text.str();
}

std::optional<std::string> save_progress(const Progress& progress, const fs::path& file) {
    std::error_code error;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), error);
    if (error) return escape_controls(file.parent_path().string()) + ": cannot create the folder: " + error.message();
    return write_file_atomically(file, progress_text(progress));
}

}  // namespace shadelab
