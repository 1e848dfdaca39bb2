// The one way ShadeLab reads a file it is given (lessons, state files, scripts, OBJ models,
// progress, shaders, a handout's images): regular files only, so a FIFO cannot hang it and a
// device cannot feed it without end; at most a size fixed for each kind of file; and any failure
// to open or read is an error naming the file, never an empty text.
#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace shadelab {

struct InputKind {
    const char* name;       // for messages: "a lesson file"
    std::size_t max_bytes;  // a larger file is refused
};

constexpr std::size_t kMiB = std::size_t(1) << 20;
constexpr InputKind kLessonFile{"a lesson file", kMiB};
constexpr InputKind kStateFile{"a state file", kMiB};
constexpr InputKind kScriptFile{"a script", kMiB};
constexpr InputKind kProgressFile{"a progress file", kMiB};
constexpr InputKind kShaderFile{"a shader file", kMiB};
constexpr InputKind kObjFile{"an OBJ file", 64 * kMiB};
constexpr InputKind kImageFile{"an image file", 16 * kMiB};

// The file's bytes; or nullopt and error, one line naming the file (control bytes escaped):
//   "FILE: cannot open: No such file or directory" (the system's reason),
//   "FILE: cannot open: it is a FIFO (named pipe), not a lesson file" (also a directory, a
//   character or block device, a socket), "'': cannot open: the file name is empty (...)",
//   "FILE: cannot read: it has more than 1 MiB, the most a lesson file may have",
//   "FILE: cannot read: Input/output error".
// A symbolic link is followed to what it names.
std::optional<std::string> read_input_file(const std::filesystem::path& file, const InputKind& kind,
                                           std::string& error);

// "it has more than 1 MiB, the most a lesson file may have": why a text larger than
// kind.max_bytes is refused (also for text that did not come through read_input_file).
std::string more_than_allowed(const InputKind& kind);

// "a FIFO (named pipe)", "a directory", ... for a file that is there but is not a regular file,
// else nullopt (a regular file, or nothing there). Follows symbolic links.
std::optional<std::string> special_file_type(const std::filesystem::path& file);

}  // namespace shadelab
