// Reading a whole file (OBJ, state, lesson, shader) with one clear message when it cannot be read.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

namespace shadelab {

// The file's bytes; or nullopt and error = "FILE: cannot open: reason", where a folder's reason is
// "it is a directory, not KIND" (KIND e.g. "an OBJ file").
std::optional<std::string> read_whole_file(const std::filesystem::path& file, const std::string& kind,
                                           std::string& error);

}  // namespace shadelab
