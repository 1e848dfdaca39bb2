#include "core/atomic_file.h"

#include "core/message_text.h"
#include "core/read_file.h"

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

namespace fs = std::filesystem;

std::string name_of(const fs::path& file) { return escape_controls(file.string()); }

std::string failure(const fs::path& file, const char* what, int error) {
    return name_of(file) + ": cannot write (" + what + "): " + std::strerror(error);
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
constexpr std::size_t kNameMax = 255;                // bytes in one part of a path (NAME_MAX on Linux)
constexpr std::size_t kTemporaryExtra = 5 + 10 + 7;  // ".tmp-", a process id, "-XXXXXX"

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

// What stands in the way of replacing file by a rename, if anything: a target that is not a
// regular file, or a folder that is not there.
std::optional<std::string> obstacle(const fs::path& file) {
    if (const auto special = special_file_type(file))
        return name_of(file) + ": cannot write: it is " + *special +
               ", not a regular file (ShadeLab only writes regular files, replacing them whole)";
    const fs::path folder = folder_of(file);
    std::error_code error;
    const fs::file_status status = fs::status(folder, error);
    if (status.type() == fs::file_type::not_found)
        return name_of(file) + ": cannot write: the folder " + name_of(folder) + " does not exist";
    if (error) return name_of(file) + ": cannot write: " + name_of(folder) + ": " + error.message();
    if (status.type() != fs::file_type::directory)
        return name_of(file) + ": cannot write: " + name_of(folder) + " is not a folder";
    return std::nullopt;
}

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

std::optional<std::string> unwritable_name(const fs::path& file) {
    for (const fs::path& part : file)
        if (part.string().size() > kNameMax)
            return "the name " + in_quotes(part.string()) + " has " + std::to_string(part.string().size()) +
                   " bytes, more than the " + std::to_string(kNameMax) + " a file system allows";
    const std::size_t name = file.filename().string().size();
    if (name + kTemporaryExtra > kNameMax)
        return "the file name " + in_quotes(file.filename().string()) + " has " + std::to_string(name) +
               " bytes; at most " + std::to_string(kNameMax - kTemporaryExtra) +
               " are accepted (it is written through a temporary file of a longer name)";
    return std::nullopt;
}

std::optional<std::string> write_file_atomically(const fs::path& requested, std::string_view contents,
                                                 IfExists if_exists) {
    // A symbolic link is written through, as a shell would: its target is replaced, the link stays.
    fs::path file = requested;
    std::error_code error_code;
    if (if_exists == IfExists::Replace && fs::is_symlink(requested, error_code)) {
        file = fs::weakly_canonical(fs::absolute(requested), error_code);
        if (error_code) return name_of(requested) + ": cannot write: " + error_code.message();
    }
    if (auto blocked = obstacle(file)) return blocked;
    const fs::path folder = folder_of(file);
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
    if (!failed && if_exists == IfExists::Replace && ::rename(temp.c_str(), file.c_str()) != 0) fail("replace");
    if (!failed && if_exists == IfExists::Keep && ::link(temp.c_str(), file.c_str()) != 0) fail("create");
    if (failed || if_exists == IfExists::Keep) ::unlink(temp.c_str());  // linked: the file has it now
    if (failed) return failure(file, failed, error);
    if (!sync_folder(folder)) return failure(file, "flush its folder to disk", errno);
    return std::nullopt;
}

}  // namespace shadelab
