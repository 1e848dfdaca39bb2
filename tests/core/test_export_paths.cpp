// Where exports go: the XDG pictures folder, ~/Pictures, the home folder, in that order; and
// names that never replace an earlier export.
#include "core/export_paths.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

TEST(ExportPaths, TheUserDirsFileNamesThePicturesFolder) {
    TempFolder home;
    fs::create_directories(home.path() / "Bilder");
    fs::create_directories(home.path() / "Pictures");
    home.write(".config/user-dirs.dirs", "# written by xdg-user-dirs-update\nXDG_DESKTOP_DIR=\"$HOME/Desktop\"\n"
                                         "XDG_PICTURES_DIR=\"$HOME/Bilder\"\n");
    EXPECT_EQ(pictures_folder("", home.path()), home.path() / "Bilder");
}

TEST(ExportPaths, XdgConfigHomeIsWhereTheUserDirsFileIs) {
    TempFolder home, config;
    fs::create_directories(config.path() / "shots");
    config.write("user-dirs.dirs", "XDG_PICTURES_DIR=\"" + (config.path() / "shots").string() + "\"\n");
    EXPECT_EQ(pictures_folder(config.path(), home.path()), config.path() / "shots");
}

TEST(ExportPaths, WithoutAUsableEntryPicturesThenHome) {
    TempFolder home;
    EXPECT_EQ(pictures_folder("", home.path()), home.path());  // no file, no ~/Pictures
    home.write(".config/user-dirs.dirs", "XDG_PICTURES_DIR=\"$HOME/Missing\"\n");
    EXPECT_EQ(pictures_folder("", home.path()), home.path());  // a folder that is not there
    fs::create_directories(home.path() / "Pictures");
    EXPECT_EQ(pictures_folder("", home.path()), home.path() / "Pictures");
    home.write(".config/user-dirs.dirs", "XDG_PICTURES_DIR=\"$HOME/\"\n");  // "$HOME/": not set
    EXPECT_EQ(pictures_folder("", home.path()), home.path() / "Pictures");
}

TEST(ExportPaths, NamesCarryTheTimeAndNeverReplaceAnEarlierExport) {
    TempFolder folder;
    std::tm local{};
    local.tm_year = 2026 - 1900;
    local.tm_mon = 11;
    local.tm_mday = 15;
    local.tm_hour = 7;
    local.tm_min = 5;
    local.tm_sec = 9;
    local.tm_isdst = -1;
    const std::time_t when = std::mktime(&local);
    const fs::path first = unused_export_name(folder.path(), when, ".png");
    EXPECT_EQ(first, folder.path() / "shadelab-20261215-070509.png");
    folder.write(first.filename(), "taken");
    const fs::path second = unused_export_name(folder.path(), when, ".png");
    EXPECT_EQ(second, folder.path() / "shadelab-20261215-070509-2.png");
    fs::create_symlink("nowhere", second);  // even a dangling link is not written through
    EXPECT_EQ(unused_export_name(folder.path(), when, ".png"), folder.path() / "shadelab-20261215-070509-3.png");
    EXPECT_EQ(unused_export_name(folder.path(), when, ".gif"), folder.path() / "shadelab-20261215-070509.gif");
}
