// Replacing a file so that a crash, a kill or a full disk never leaves it half-written: the new
// contents go to a temporary file in the same folder, which is flushed to disk (fsync), renamed
// over the old file (atomic on POSIX), and then the folder is flushed too, so the rename survives
// a power cut. Until the rename the old file is untouched; after it the new one is complete. A kill
// in between leaves only a stray "NAME.tmp-PID-XXXXXX" file next to it (PID: the writer's process
// id), which the next write of NAME removes, since its writer is dead.
//
// Only a regular file, or a name where nothing is yet, is replaced this way. A device, a FIFO, a
// socket or a directory in its place is refused with a message (a rename would put a regular file
// where /dev/null was); a symbolic link is written through, so its target is replaced and the
// link stays. (Something else could still appear there between the check and the rename.)
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

// What a write does where a file already is: replace it, or keep it and fail ("FILE: cannot write
// (create): File exists"). Keep is decided by link(2), atomically: nothing made between a check and
// the write can be overwritten.
enum class IfExists { Replace, Keep };

// nullopt on success, else "FILE: cannot write (STEP): reason" (the old file is then as it was, unless
// only the final folder flush failed), "FILE: cannot write: it is a character device, not a regular
// file (...)" or "FILE: cannot write: the folder F does not exist" (or "F is not a folder"). The
// new file gets the permissions of any new file (0666 less the umask).
std::optional<std::string> write_file_atomically(const std::filesystem::path& file, std::string_view contents,
                                                 IfExists if_exists = IfExists::Replace);

// Removes the temporary files of earlier writes of file whose writer process no longer exists
// (killed mid-write). A live writer's is left alone, and so is one whose PID was since reused,
// until that process ends too; so is anything not named like a temporary. Best effort: a file
// that cannot be removed stays. write_file_atomically calls it first. (A writer in another PID
// namespace, e.g. a container sharing the folder, looks dead: its write then fails cleanly.)
void remove_stale_temporaries(const std::filesystem::path& file);

// Why a file of this name could never be written (a part of the path longer than the system's
// 255 bytes, or a file name too long for its temporary file to fit), else nullopt; for checking
// output names before any work is done.
std::optional<std::string> unwritable_name(const std::filesystem::path& file);

}  // namespace shadelab
