#include "core/atomic_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shadelab {

namespace {

std::string failure(const std::filesystem::path& file, const char* what, int error) {
    return file.string() + ": cannot write (" + what + "): " + std::strerror(error);
}

bool write_all(int fd, std::string_view contents) {
    while (!contents.empty()) {
        const ssize_t written = ::write(fd, contents.data(), contents.size());
        if (written < 0 && errno == EINTR) continue;
        if (written < 0) return false;
        contents.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

// Flushes the folder's entries (the rename) to disk.
bool sync_folder(const std::filesystem::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool synced = ::fsync(fd) == 0;
    const int error = errno;
    ::close(fd);
    errno = error;
    return synced;
}

}  // namespace

std::optional<std::string> write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
    const std::filesystem::path folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
    std::error_code ignored;
    if (!std::filesystem::is_directory(folder, ignored))
        return file.string() + ": cannot write: the folder " + folder.string() + " does not exist";
    std::string temp = (folder / (file.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return failure(file, "create a temporary file", errno);
    const mode_t umask_now = ::umask(0);   // mkstemp makes 0600; give it the usual permissions
    ::umask(umask_now);
    ::fchmod(fd, 0666 & ~umask_now);

    const char* failed = nullptr;   // the first step that failed, with its errno
    int error = 0;
    const auto fail = [&](const char* what) {
        if (failed) return;
        failed = what;
        error = errno;
    };
    if (!write_all(fd, contents))
        fail("write");
    else if (::fsync(fd) != 0)
        fail("flush to disk");
    if (::close(fd) != 0) fail("close");
    if (!failed && ::rename(temp.c_str(), file.c_str()) != 0) fail("replace");
    if (failed) {
        ::unlink(temp.c_str());
        return failure(file, failed, error);
    }
    if (!sync_folder(folder)) return failure(file, "flush its folder to disk", errno);
    return std::nullopt;
}

}  // namespace shadelab
