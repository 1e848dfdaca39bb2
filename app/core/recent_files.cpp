#include "core/recent_files.h"

#include "core/atomic_file.h"
#include "core/read_file.h"
#include "core/xdg_paths.h"

#include <algorithm>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {
constexpr InputKind kRecentFilesList{"the list of recent files", kMiB};
}

std::optional<fs::path> recent_files_path(std::string_view xdg_state_home, std::string_view home) {
    return xdg_file(xdg_state_home, home, ".local/state", "recent-files");
}

std::optional<fs::path> default_recent_files_path() {
    return xdg_file_from_environment("XDG_STATE_HOME", ".local/state", "recent-files");
}

RecentFiles read_recent_files(const fs::path& list_file) {
    std::error_code error;
    if (!fs::exists(list_file, error) && !error) return {};
    RecentFiles result;
    std::string unreadable;
    const auto text = read_input_file(list_file, kRecentFilesList, unreadable);
    if (!text) {
        result.error = unreadable;
        return result;
    }
    result.files = recent_files_from_text(*text);
    return result;
}

std::vector<fs::path> recent_files_from_text(std::string_view text) {
    std::vector<fs::path> files;
    std::istringstream lines{std::string(text)};
    for (std::string line; std::getline(lines, line) && files.size() < kMaxRecentFiles;)
        if (fs::path(line).is_absolute()) files.emplace_back(line);
    return files;
}

std::string recent_files_text(const std::vector<fs::path>& files) {
    std::string text;
    for (const fs::path& f : files)
        if (f.string().find('\n') == std::string::npos) text += f.string() + "\n";  // one path a line
    return text;
}

std::vector<fs::path> with_recent(const std::vector<fs::path>& files, const fs::path& file) {
    std::error_code error;
    const fs::path absolute = fs::absolute(file, error).lexically_normal();
    std::vector<fs::path> list{error ? file : absolute};
    for (const fs::path& f : files)
        if (f != list.front() && list.size() < kMaxRecentFiles) list.push_back(f);
    return list;
}

std::optional<std::string> write_recent_files(const fs::path& list_file, const std::vector<fs::path>& files) {
    std::error_code error;
    fs::create_directories(list_file.parent_path(), error);
    if (error) return list_file.parent_path().string() + ": cannot make the folder: " + error.message();
    return write_file_atomically(list_file, recent_files_text(files));
}

}  // namespace shadelab
