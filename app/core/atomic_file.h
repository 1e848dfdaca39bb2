// Replacing a file so that a crash, a kill or a full disk never leaves it half-written: the new
// contents go to a temporary file in the same folder, which is flushed to disk (fsync), renamed
// over the old file (atomic on POSIX), and then the folder is flushed too, so the rename survives
// a power cut. Until the rename the old file is untouched; after it the new one is complete. A kill
// in between leaves only a stray "NAME.tmp-XXXXXX" file next to it.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

// nullopt on success, else "FILE: cannot write (STEP): reason" (the old file is then as it was, unless
// only the final folder flush failed). The folder must exist. The new file gets the permissions
// of any new file (0666 less the umask).
std::optional<std::string> write_file_atomically(const std::filesystem::path& file, std::string_view contents);

}  // namespace shadelab
