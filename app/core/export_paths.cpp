#include "core/export_paths.h"

#include "core/read_file.h"

#include <cstdlib>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

constexpr InputKind kUserDirsFile{"an XDG user-dirs file", 64 * 1024};

bool is_folder(const fs::path& folder) {
    std::error_code error;
    return !folder.empty() && fs::is_directory(folder, error);
}

// The XDG_PICTURES_DIR line's value with $HOME replaced, or empty when the file has none.
fs::path pictures_entry(const std::string& text, const fs::path& home) {
    std::istringstream lines(text);
    std::string line;
    fs::path found;
    while (std::getline(lines, line)) {
        const std::string key = "XDG_PICTURES_DIR=";
        if (line.rfind(key, 0) != 0) continue;
        std::string value = line.substr(key.size());
        if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
        if (value.rfind("$HOME", 0) == 0) {
            const std::string rest = value.substr(5);
            found = rest.empty() || rest == "/" ? fs::path() : home / fs::path(rest).relative_path();
        } else if (!value.empty() && value.front() == '/') found = value;
        else found.clear();  // neither form: the spec allows only these two
    }
    return found;
}

}  // namespace

fs::path pictures_folder(const fs::path& config_home, const fs::path& home) {
    const fs::path config = !config_home.empty() ? config_home : home.empty() ? fs::path() : home / ".config";
    if (!config.empty()) {
        std::string error;
        if (const auto text = read_input_file(config / "user-dirs.dirs", kUserDirsFile, error))
            if (const fs::path entry = pictures_entry(*text, home); is_folder(entry)) return entry;
    }
    if (is_folder(home / "Pictures")) return home / "Pictures";
    return home.empty() ? fs::path(".") : home;
}

fs::path default_pictures_folder() {
    const char* config = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    return pictures_folder(config ? config : "", home ? home : "");
}

fs::path unused_export_name(const fs::path& folder, std::time_t when, const std::string& extension) {
    std::tm local{};
    localtime_r(&when, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "shadelab-%Y%m%d-%H%M%S", &local);
    fs::path name = folder / (stamp + extension);
    for (int n = 2;; ++n) {
        std::error_code error;
        if (!fs::exists(fs::symlink_status(name, error))) break;  // nothing there, not even a dangling link
        name = folder / (std::string(stamp) + "-" + std::to_string(n) + extension);
    }
    return name;
}

}  // namespace shadelab
