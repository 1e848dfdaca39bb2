// Files that are not regular files, for the tests of what ShadeLab refuses to read or replace: a
// FIFO, and a copy of /dev/null's device node (mknod needs root or CAP_MKNOD: a test without it
// skips, saying why).
#pragma once
#include <filesystem>
#include <sys/stat.h>
#include <sys/sysmacros.h>

namespace shadelab::test {

inline bool make_fifo(const std::filesystem::path& file) { return ::mkfifo(file.c_str(), 0644) == 0; }

// A character device like /dev/null (major 1, minor 3); false when mknod is not permitted here.
inline bool make_null_device(const std::filesystem::path& file) {
    return ::mknod(file.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0;
}

inline bool is_character_device(const std::filesystem::path& file) {
    return std::filesystem::is_character_file(std::filesystem::symlink_status(file));
}

}  // namespace shadelab::test

// Skips the test when the device node cannot be made here (not root).
#define SKIP_UNLESS_NULL_DEVICE(path)                                                                   \
    do {                                                                                                \
        if (!::shadelab::test::make_null_device(path))                                                  \
            GTEST_SKIP() << "mknod is not permitted here (it needs root or CAP_MKNOD): no device node"; \
    } while (false)
