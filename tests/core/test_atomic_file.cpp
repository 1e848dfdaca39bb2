// The one writer: a regular file or a new name is replaced atomically; a device, a FIFO or a
// directory in the way is refused and left as it was (a rename would have put a regular file
// where the device was); a symbolic link is written through. Messages say what is true.
#include "core/atomic_file.h"

#include "support/special_files.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

TEST(AtomicFile, WritesANewFileAndReplacesARegularOne) {
    TempFolder folder;
    const fs::path file = folder.path() / "a.txt";
    EXPECT_EQ(write_file_atomically(file, "one"), std::nullopt);
    EXPECT_EQ(write_file_atomically(file, "two"), std::nullopt);
    EXPECT_EQ(contents(file), "two");
    EXPECT_EQ(file_names_in(folder.path()), std::vector<std::string>{"a.txt"});
}

// Keep (new-lesson): a new name is written, a file already there, or a link to one, is kept as it
// was, and no temporary file is left either way.
TEST(AtomicFile, KeepWritesANewFileButNeverOneThatExists) {
    TempFolder folder;
    const fs::path file = folder.path() / "a.txt", link = folder.path() / "b.txt";
    EXPECT_EQ(write_file_atomically(file, "one", IfExists::Keep), std::nullopt);
    EXPECT_EQ(contents(file), "one");
    const auto refused = write_file_atomically(file, "two", IfExists::Keep);
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("cannot write (create): File exists"), std::string::npos) << *refused;
    fs::create_symlink(file, link);
    EXPECT_TRUE(write_file_atomically(link, "three", IfExists::Keep));
    EXPECT_EQ(contents(file), "one");
    EXPECT_EQ(file_names_in(folder.path()), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(AtomicFile, ADeviceNodeIsRefusedAndStaysADevice) {
    TempFolder folder;
    const fs::path node = folder.path() / "null.png";
    SKIP_UNLESS_NULL_DEVICE(node);
    EXPECT_EQ(write_file_atomically(node, "png"),
              node.string() +
                  ": cannot write: it is a character device, not a regular file (ShadeLab only writes regular "
                  "files, replacing them whole)");
    EXPECT_TRUE(test::is_character_device(node));
    EXPECT_EQ(file_names_in(folder.path()), std::vector<std::string>{"null.png"}) << "no temporary file left";
}

TEST(AtomicFile, AFifoAndADirectoryAreRefusedWithoutWaiting) {
    TempFolder folder;
    const fs::path fifo = folder.path() / "pipe.json";
    ASSERT_TRUE(test::make_fifo(fifo));
    EXPECT_NE(write_file_atomically(fifo, "{}")
                  .value_or("")
                  .find(": cannot write: it is a FIFO (named pipe), not a "
                        "regular file"),
              std::string::npos);
    EXPECT_TRUE(fs::is_fifo(fifo));
    const fs::path dir = folder.path() / "dir.png";
    fs::create_directory(dir);
    EXPECT_NE(
        write_file_atomically(dir, "x").value_or("").find(": cannot write: it is a directory, not a regular file"),
        std::string::npos);
    EXPECT_TRUE(fs::is_directory(dir));
}

TEST(AtomicFile, ASymbolicLinkIsWrittenThrough) {
    TempFolder folder;
    const fs::path target = folder.write("real/target.txt", "old");
    const fs::path link = folder.path() / "link.txt";
    fs::create_symlink(target, link);
    ASSERT_EQ(write_file_atomically(link, "new"), std::nullopt);
    EXPECT_TRUE(fs::is_symlink(link)) << "the link stays a link";
    EXPECT_EQ(contents(target), "new");

    const fs::path to_device = folder.path() / "to-null.png";
    fs::create_symlink("/dev/null", to_device);
    EXPECT_NE(write_file_atomically(to_device, "x").value_or("").find("it is a character device"), std::string::npos)
        << "a link to a device is refused like the device";
    EXPECT_TRUE(fs::is_symlink(to_device));
}

TEST(AtomicFile, AMissingFolderAndAFileInPlaceOfTheFolderAreNamedForWhatTheyAre) {
    TempFolder folder;
    const fs::path missing = folder.path() / "no_folder" / "f";
    EXPECT_EQ(write_file_atomically(missing, "x"),
              missing.string() + ": cannot write: the folder " + missing.parent_path().string() + " does not exist");
    const fs::path file = folder.write("plain", "x");
    EXPECT_EQ(write_file_atomically(file / "f", "x"),
              (file / "f").string() + ": cannot write: " + file.string() + " is not a folder");
}

TEST(AtomicFile, NamesTooLongToWriteAreKnownBeforehand) {
    EXPECT_EQ(unwritable_name("out/a.png"), std::nullopt);
    EXPECT_EQ(unwritable_name(std::string(233, 'x')), std::nullopt);
    EXPECT_NE(unwritable_name(std::string(234, 'x')).value_or("").find("at most 233 are accepted"), std::string::npos);
    EXPECT_NE(unwritable_name(std::string(300, 'd') + "/a.png").value_or("").find("has 300 bytes, more than the 255"),
              std::string::npos);
}
