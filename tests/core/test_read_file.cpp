// The bounded reader every input goes through: regular files only (a FIFO is refused at once
// instead of hanging, a device instead of being read without end), a size limit per kind of file,
// and a read error is an error naming the file.
#include "core/read_file.h"

#include "support/special_files.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <unistd.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

std::string read_error(const fs::path& file, const InputKind& kind = kStateFile) {
    std::string error;
    const auto text = read_input_file(file, kind, error);
    EXPECT_FALSE(text) << file;
    return error;
}

}  // namespace

TEST(ReadFile, ARegularFileIsReadWhole) {
    TempFolder folder;
    const std::string bytes("a\0b\xff\n", 5);
    const fs::path file = folder.write("s.state", bytes);
    std::string error;
    EXPECT_EQ(read_input_file(file, kStateFile, error), bytes);
    fs::create_symlink(file, folder.path() / "link.state");
    EXPECT_EQ(read_input_file(folder.path() / "link.state", kStateFile, error), bytes) << "a link is followed";
}

TEST(ReadFile, WhatIsNotARegularFileIsRefusedByWhatItIs) {
    TempFolder folder;
    const fs::path fifo = folder.path() / "pipe.state";
    ASSERT_TRUE(test::make_fifo(fifo));
    EXPECT_EQ(read_error(fifo), fifo.string() + ": cannot open: it is a FIFO (named pipe), not a state file");
    EXPECT_EQ(read_error(folder.path()), folder.path().string() + ": cannot open: it is a directory, not a state file");
    EXPECT_EQ(read_error("/dev/zero"), "/dev/zero: cannot open: it is a character device, not a state file");
    EXPECT_EQ(read_error(folder.path() / "none.state"),
              (folder.path() / "none.state").string() + ": cannot open: No such file or directory");
    EXPECT_EQ(read_error(""), "'': cannot open: the file name is empty (expected a state file)");
}

TEST(ReadFile, EachKindHasASizeLimit) {
    TempFolder folder;
    const fs::path file = folder.write("big.state", "");
    ASSERT_EQ(::truncate(file.c_str(), off_t(kStateFile.max_bytes) + 1), 0);  // sparse: no disk used
    EXPECT_EQ(read_error(file),
              file.string() + ": cannot read: it has more than 1 MiB, the most a state file may have");
    ASSERT_EQ(::truncate(file.c_str(), off_t(kStateFile.max_bytes)), 0);
    std::string error;
    EXPECT_EQ(read_input_file(file, kStateFile, error)->size(), kStateFile.max_bytes) << error;
    EXPECT_EQ(read_error(file, InputKind{"a test file", 10}),
              file.string() + ": cannot read: it has more than 10 bytes, the most a test file may have");
}

TEST(ReadFile, AFailedReadIsAnErrorNamingTheFile) {
    // /proc/self/mem is a regular file whose first page is not mapped: reading it fails with EIO.
    TempFolder folder;
    const fs::path link = folder.path() / "mem.state";
    fs::create_symlink("/proc/self/mem", link);
    EXPECT_EQ(read_error(link), link.string() + ": cannot read: Input/output error");
}

TEST(ReadFile, ControlBytesInTheNameAreEscaped) {
    TempFolder folder;
    EXPECT_EQ(read_error(folder.path() / "a\x1b[2J.state"),
              (folder.path() / "a\\x1b[2J.state").string() + ": cannot open: No such file or directory");
}
