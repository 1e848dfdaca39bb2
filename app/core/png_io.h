// PNG files, and PNGs in memory (stb_image). Writing goes to a temporary file beside the target
// and is renamed into place (core/atomic_file.h), so a failed or interrupted write never leaves a
// half-written PNG.
#pragma once
#include "core/image.h"

#include <filesystem>
#include <optional>
#include <string>

namespace shadelab {

// The PNG file's bytes, in memory (for a data: URI); empty only if stb cannot encode the image.
std::string encode_png(const Image& image);

// Returns an error message, or nothing on success.
std::optional<std::string> write_png(const std::filesystem::path& path, const Image& image);
std::optional<Image> read_png(const std::filesystem::path& path);

}  // namespace shadelab
