#include "core/read_file.h"

#include "core/message_text.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shadelab {

namespace {

std::string what_it_is(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

std::string size_text(std::size_t bytes) {
    if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
    return std::to_string(bytes) + " bytes";
}

std::string name_of(const std::filesystem::path& file) { return escape_controls(file.string()); }

// Closes the descriptor on every way out.
class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    ~Descriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

}  // namespace

std::string more_than_allowed(const InputKind& kind) {
    return "it has more than " + size_text(kind.max_bytes) + ", the most " + kind.name + " may have";
}

std::optional<std::string> special_file_type(const std::filesystem::path& file) {
    struct stat status {};
    if (::stat(file.c_str(), &status) != 0 || S_ISREG(status.st_mode)) return std::nullopt;
    return what_it_is(status.st_mode);
}

std::optional<std::string> read_input_file(const std::filesystem::path& file, const InputKind& kind,
                                           std::string& error) {
    const auto fail = [&](std::string reason) -> std::optional<std::string> {
        error = std::move(reason);
        return std::nullopt;
    };
    if (file.empty()) return fail("'': cannot open: the file name is empty (expected " + std::string(kind.name) + ")");
    const std::string name = name_of(file);
    // Looked at before it is opened: opening a FIFO waits for a writer, and a device may act on it.
    struct stat status {};
    if (::stat(file.c_str(), &status) != 0) return fail(name + ": cannot open: " + std::strerror(errno));
    if (!S_ISREG(status.st_mode))
        return fail(name + ": cannot open: it is " + what_it_is(status.st_mode) + ", not " + kind.name);
    const std::string too_large = name + ": cannot read: " + more_than_allowed(kind);
    if (std::size_t(status.st_size) > kind.max_bytes) return fail(too_large);

    // O_NONBLOCK: should the file have been swapped for a FIFO since, opening it does not wait.
    const Descriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
    if (fd.get() < 0) return fail(name + ": cannot open: " + std::strerror(errno));
    if (::fstat(fd.get(), &status) != 0) return fail(name + ": cannot read: " + std::strerror(errno));
    if (!S_ISREG(status.st_mode))
        return fail(name + ": cannot open: it is " + what_it_is(status.st_mode) + ", not " + kind.name);

    std::string text;
    char buffer[64 * 1024];
    while (true) {
        const ssize_t got = ::read(fd.get(), buffer, sizeof buffer);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) return fail(name + ": cannot read: " + std::strerror(errno));
        if (got == 0) return text;
        text.append(buffer, std::size_t(got));
        if (text.size() > kind.max_bytes) return fail(too_large);  // it grew while being read
    }
}

}  // namespace shadelab
