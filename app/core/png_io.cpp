#include "core/png_io.h"

#include "core/atomic_file.h"

#include <csetjmp>
#include <cstring>
#include <png.h>
#include <stb_image.h>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

int libpng_filters(PngFilters filters) {
    switch (filters) {
        case PngFilters::None: return PNG_FILTER_NONE;
        case PngFilters::Sub: return PNG_FILTER_SUB;
        case PngFilters::Up: return PNG_FILTER_UP;
        case PngFilters::Paeth: return PNG_FILTER_PAETH;
        case PngFilters::Fast: return PNG_FAST_FILTERS;
        case PngFilters::All: return PNG_ALL_FILTERS;
    }
    return PNG_ALL_FILTERS;
}

bool opaque(const Image& image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4)
        if (image.rgba[i] != 255) return false;
    return true;
}

// libpng reports errors by longjmp; nothing with a destructor lives between setjmp and the calls
// that may jump, so the jump skips no cleanup.
bool encode(const Image& image, const PngEncoding& encoding, std::string& png) {
    png_structp writer = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!writer) return false;
    png_infop info = png_create_info_struct(writer);
    if (!info || setjmp(png_jmpbuf(writer))) {
        png_destroy_write_struct(&writer, &info);
        return false;
    }
    const auto append = [](png_structp w, png_bytep data, png_size_t size) {
        static_cast<std::string*>(png_get_io_ptr(w))->append(reinterpret_cast<const char*>(data), size);
    };
    png_set_write_fn(writer, &png, append, nullptr);
    png_set_compression_level(writer, encoding.zlib_level);
    png_set_filter(writer, PNG_FILTER_TYPE_BASE, libpng_filters(encoding.filters));
    const bool rgb = opaque(image);  // a quarter less to compress; read back, alpha is 255 again
    png_set_IHDR(writer, info, png_uint_32(image.width), png_uint_32(image.height), 8,
                 rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
                 PNG_FILTER_TYPE_BASE);
    png_write_info(writer, info);
    if (rgb) png_set_filler(writer, 0, PNG_FILLER_AFTER);  // drop the alpha byte of each pixel
    for (int y = 0; y < image.height; ++y) png_write_row(writer, image.at(0, y));
    png_write_end(writer, nullptr);
    png_destroy_write_struct(&writer, &info);
    return true;
}

}  // namespace

std::string encode_png(const Image& image, const PngEncoding& encoding) {
    std::string png;
    if (image.width <= 0 || image.height <= 0 || !encode(image, encoding, png)) return {};
    return png;
}

std::optional<std::string> write_png(const fs::path& path, const Image& image) {
    const std::string png = encode_png(image);
    if (png.empty()) return path.string() + ": cannot encode the PNG";
    return write_file_atomically(path, png);
}

std::optional<Image> read_png(const fs::path& path) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (!pixels) return std::nullopt;
    Image image(width, height);
    std::memcpy(image.rgba.data(), pixels, image.rgba.size());
    stbi_image_free(pixels);
    return image;
}

}  // namespace shadelab
