#include "core/atomic_file.h"

#include <cerrno>
#include <charconv>
#include <csignal>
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

std::filesystem::path folder_of(const std::filesystem::path& file) {
    return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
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

// The temporary files of NAME are "NAME.tmp-PID-XXXXXX": the writer's process id, then mkstemp's
// six random characters.
std::string temporary_name_start(const std::filesystem::path& file) { return file.filename().string() + ".tmp-"; }
constexpr std::string_view kRandomEnd = "-XXXXXX";

// The writer's process id in the name of one of file's temporary files, else 0.
pid_t temporary_writer(std::string_view name, const std::filesystem::path& file) {
    const std::string start = temporary_name_start(file);
    if (!name.starts_with(start)) return 0;
    name.remove_prefix(start.size());  // "PID-XXXXXX"
    pid_t pid = 0;
    const auto [end, error] = std::from_chars(name.data(), name.data() + name.size(), pid);
    const std::string_view rest = name.substr(static_cast<std::size_t>(end - name.data()));
    return error == std::errc{} && pid > 0 && rest.size() == kRandomEnd.size() && rest.front() == '-' ? pid : 0;
}

bool process_exists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }  // EPERM: another user's

}  // namespace

void remove_stale_temporaries(const std::filesystem::path& file) {
    std::error_code error;
    for (std::filesystem::directory_iterator it(folder_of(file), error), end; !error && it != end;
         it.increment(error)) {
        const pid_t writer = temporary_writer(it->path().filename().string(), file);
        if (writer != 0 && writer != ::getpid() && !process_exists(writer)) {
            std::error_code ignored;
            std::filesystem::remove(it->path(), ignored);
        }
    }
}

std::optional<std::string> write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
    const std::filesystem::path folder = folder_of(file);
    std::error_code ignored;
    if (!std::filesystem::is_directory(folder, ignored))
        return file.string() + ": cannot write: the folder " + folder.string() + " does not exist";
    remove_stale_temporaries(file);
    std::string temp = (folder / (temporary_name_start(file) + std::to_string(::getpid()))).string() +
                       std::string(kRandomEnd);
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return failure(file, "create a temporary file", errno);
    const mode_t umask_now = ::umask(0);  // mkstemp makes 0600; give it the usual permissions
    ::umask(umask_now);
    ::fchmod(fd, 0666 & ~umask_now);

    const char* failed = nullptr;  // the first step that failed, with its errno
    int error = 0;
    const auto fail = [&](const char* what) {
        if (failed) return;
        failed = what;
        error = errno;
    };
    if (!write_all(fd, contents)) fail("write");
    else if (::fsync(fd) != 0) fail("flush to disk");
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
