// Where ShadeLab keeps a file of its own per user, after the XDG base directory specification.
#pragma once
#include <filesystem>
#include <optional>
#include <string_view>

namespace shadelab {

// xdg_home/shadelab/name, or home/fallback/shadelab/name where xdg_home is empty or relative (the
// spec ignores a relative one); nullopt where home is empty too. For example ("", "/home/u",
// ".local/share", "progress.toml") gives /home/u/.local/share/shadelab/progress.toml.
std::optional<std::filesystem::path> xdg_file(std::string_view xdg_home, std::string_view home,
                                              const std::filesystem::path& fallback, const std::filesystem::path& name);
// The same from the environment: $variable (e.g. XDG_DATA_HOME) and $HOME.
std::optional<std::filesystem::path> xdg_file_from_environment(const char* variable,
                                                               const std::filesystem::path& fallback,
                                                               const std::filesystem::path& name);

}  // namespace shadelab
