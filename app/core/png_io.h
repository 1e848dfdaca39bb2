// PNG files, and PNGs in memory: written with libpng (zlib), read with stb_image. Writing goes to
// a temporary file beside the target and is renamed into place (core/atomic_file.h), so a failed
// or interrupted write never leaves a half-written PNG.
#pragma once
#include "core/image.h"

#include <filesystem>
#include <optional>
#include <string>

namespace shadelab {

// The row filters libpng may choose from, row by row (Fast: none, Sub and Up; All: Average and
// Paeth too).
enum class PngFilters { None, Sub, Up, Paeth, Fast, All };
// How hard zlib works, and which row filters libpng may use. The default was chosen by measurement
// (`png/...` in tests/bench/render_bench.cpp, an 800x600 frame of the default state as a lesson shot
// is, on the project's 2-core machine under load): zlib level 1 without row filters took 7 ms for
// 81 kB, level 6 15 ms for 50 kB, level 6 with every filter (libpng's default) 60 ms for 57 kB, and
// level 9 with Sub up to 380 ms for 38 kB; stb_image_write, used before, wrote 124 kB. Filters
// cost more than they save on these smooth, mostly flat pictures at low levels.
struct PngEncoding {
    int zlib_level = 1;  // 0 (store) .. 9 (smallest)
    PngFilters filters = PngFilters::None;
};

// The PNG file's bytes, in memory (for a data: URI); empty only if the image cannot be encoded.
// An opaque image is written as RGB (alpha reads back as 255), any other as RGBA.
std::string encode_png(const Image& image, const PngEncoding& encoding = {});

// Returns an error message, or nothing on success.
std::optional<std::string> write_png(const std::filesystem::path& path, const Image& image);
std::optional<Image> read_png(const std::filesystem::path& path);

}  // namespace shadelab
