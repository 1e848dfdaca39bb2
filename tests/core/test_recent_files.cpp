// The recent files: where the list is kept (XDG_STATE_HOME), newest first without repeats, bounded,
// and read back as written.
#include "core/recent_files.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

TEST(RecentFiles, TheListIsInXdgStateHomeOrUnderHome) {
    EXPECT_EQ(recent_files_path("/x/state", "/home/u"), fs::path("/x/state/shadelab/recent-files"));
    EXPECT_EQ(recent_files_path("", "/home/u"), fs::path("/home/u/.local/state/shadelab/recent-files"));
    EXPECT_EQ(recent_files_path("relative", "/home/u"), fs::path("/home/u/.local/state/shadelab/recent-files"));
    EXPECT_EQ(recent_files_path("", ""), std::nullopt);
}

TEST(RecentFiles, NewestFirstOnceAndAtMostTheBound) {
    std::vector<fs::path> list;
    for (int i = 0; i < int(kMaxRecentFiles) + 3; ++i) list = with_recent(list, "/f/" + std::to_string(i));
    ASSERT_EQ(list.size(), kMaxRecentFiles);
    EXPECT_EQ(list.front(), fs::path("/f/" + std::to_string(kMaxRecentFiles + 2)));
    list = with_recent(list, "/f/5");
    EXPECT_EQ(list.front(), fs::path("/f/5"));
    EXPECT_EQ(std::count(list.begin(), list.end(), fs::path("/f/5")), 1);
    EXPECT_EQ(with_recent({}, "a.state").front(), fs::absolute("a.state"));  // kept absolute
}

TEST(RecentFiles, WrittenIntoANewFolderAndReadBack) {
    TempFolder state;
    const fs::path list_file = state.path() / "shadelab" / "recent-files";
    EXPECT_TRUE(read_recent_files(list_file).files.empty());  // none yet, and no error
    EXPECT_FALSE(read_recent_files(list_file).error);
    const std::vector<fs::path> files{"/a/one.state", "/b/two.state"};
    ASSERT_EQ(write_recent_files(list_file, files), std::nullopt);
    const RecentFiles read = read_recent_files(list_file);
    EXPECT_EQ(read.files, files);
    EXPECT_FALSE(read.error);
}

TEST(RecentFiles, LinesThatAreNoAbsolutePathAreSkipped) {
    TempFolder state;
    const fs::path list_file = state.write("recent-files", "/a/one.state\nrelative.state\n\n/b/two.state\n");
    EXPECT_EQ(read_recent_files(list_file).files, (std::vector<fs::path>{"/a/one.state", "/b/two.state"}));
}

TEST(RecentFiles, AListThatCannotBeReadSaysWhy) {
    TempFolder state;
    fs::create_directories(state.path() / "recent-files");  // a folder where the file should be
    const RecentFiles read = read_recent_files(state.path() / "recent-files");
    EXPECT_TRUE(read.files.empty());
    ASSERT_TRUE(read.error);
    EXPECT_NE(read.error->find("directory"), std::string::npos) << *read.error;
}
