#include "core/xdg_paths.h"

#include <cstdlib>

namespace shadelab {

namespace fs = std::filesystem;

std::optional<fs::path> xdg_file(std::string_view xdg_home, std::string_view home, const fs::path& fallback,
                                 const fs::path& name) {
    const fs::path xdg(xdg_home);
    if (xdg.is_absolute()) return xdg / "shadelab" / name;
    if (home.empty()) return std::nullopt;
    return fs::path(home) / fallback / "shadelab" / name;
}

std::optional<fs::path> xdg_file_from_environment(const char* variable, const fs::path& fallback,
                                                  const fs::path& name) {
    const char* xdg = std::getenv(variable);
    const char* home = std::getenv("HOME");
    return xdg_file(xdg ? xdg : "", home ? home : "", fallback, name);
}

}  // namespace shadelab
