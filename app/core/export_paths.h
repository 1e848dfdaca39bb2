// Where exported pictures and animations go, and under which names: the user's pictures folder
// as the XDG user-dirs say (or a folder given with --export-dir), and names that never overwrite
// an earlier export (shadelab-YYYYMMDD-HHMMSS.png, then -2, -3, ... within the same second).
#pragma once
#include <ctime>
#include <filesystem>
#include <string>

namespace shadelab {

// XDG_PICTURES_DIR from config_home/user-dirs.dirs (config_home empty: home/.config), when that
// folder exists; else home/Pictures if it exists; else home (empty home: the current folder).
// In the file, a value is "$HOME/..." or an absolute path; "$HOME/" alone means "not set".
std::filesystem::path pictures_folder(const std::filesystem::path& config_home, const std::filesystem::path& home);
// The same from $XDG_CONFIG_HOME and $HOME.
std::filesystem::path default_pictures_folder();

// folder/shadelab-YYYYMMDD-HHMMSS.EXTENSION (local time), or with -2, -3, ... before the
// extension, the first name where nothing is yet. extension: ".png", ".gif".
std::filesystem::path unused_export_name(const std::filesystem::path& folder, std::time_t when,
                                         const std::string& extension);

}  // namespace shadelab
