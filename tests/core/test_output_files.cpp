// What a run wrote, taken back when it fails: the files, and the folders made for them, but no
// folder that was there before and nothing else in it.
#include "core/output_files.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

TEST(OutputFiles, FoldersAreMadeForTheFilesAndTakenBackWithThem) {
    TempFolder folder;
    folder.write("kept/old.txt", "old");
    OutputFiles outputs;
    ASSERT_EQ(outputs.write(folder.path() / "kept" / "new.txt", "new"), std::nullopt);
    ASSERT_EQ(outputs.create_folder(folder.path() / "made" / "deeper"), std::nullopt);
    ASSERT_EQ(outputs.write(folder.path() / "made" / "deeper" / "a.txt", "a"), std::nullopt);
    EXPECT_EQ(outputs.files_written(), 2u);
    EXPECT_TRUE(fs::exists(folder.path() / "made" / "deeper" / "a.txt"));
    outputs.remove_all();
    EXPECT_EQ(file_names_in(folder.path()), std::vector<std::string>{"kept"});
    EXPECT_EQ(file_names_in(folder.path() / "kept"), std::vector<std::string>{"old.txt"});
}

TEST(OutputFiles, AFolderInTheWayOfAFileIsNamed) {
    TempFolder folder;
    const fs::path file = folder.write("out", "a file where the folder should be");
    OutputFiles outputs;
    EXPECT_EQ(outputs.create_folder(file / "sub"),
              "cannot create the folder " + (file / "sub").string() + ": " + file.string() + " is not a folder");
    EXPECT_EQ(outputs.files_written(), 0u);
}
