// The files opened or saved from the window, newest first, kept for the next session in
// $XDG_STATE_HOME/shadelab/recent-files (the XDG place for "recently used files"; default
// ~/.local/state/shadelab/recent-files): one absolute path a line, written atomically.
#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

inline constexpr std::size_t kMaxRecentFiles = 10;

// xdg_state_home/shadelab/recent-files, or home/.local/state/shadelab/recent-files where
// xdg_state_home is empty or relative (as the XDG spec says); nullopt where home is empty too.
std::optional<std::filesystem::path> recent_files_path(std::string_view xdg_state_home, std::string_view home);
// The same from $XDG_STATE_HOME and $HOME.
std::optional<std::filesystem::path> default_recent_files_path();

struct RecentFiles {
    std::vector<std::filesystem::path> files;  // newest first, at most kMaxRecentFiles
    std::optional<std::string> error;          // the list could not be read ("FILE: ..."); files is then empty
};
// No file yet is an empty list, not an error. Lines that are not absolute paths are skipped.
RecentFiles read_recent_files(const std::filesystem::path& list_file);
// The list in a file's text: its absolute paths, the first kMaxRecentFiles.
std::vector<std::filesystem::path> recent_files_from_text(std::string_view text);
// The file's text for a list (a path with a line break in its name is left out).
std::string recent_files_text(const std::vector<std::filesystem::path>& files);
// file (made absolute) first, once, then the others, cut at kMaxRecentFiles.
std::vector<std::filesystem::path> with_recent(const std::vector<std::filesystem::path>& files,
                                               const std::filesystem::path& file);
// Writes the list, making its folder; nullopt or the message of core/atomic_file.h.
std::optional<std::string> write_recent_files(const std::filesystem::path& list_file,
                                              const std::vector<std::filesystem::path>& files);

}  // namespace shadelab
