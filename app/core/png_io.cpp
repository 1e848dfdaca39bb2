#include "core/png_io.h"

#include "core/atomic_file.h"

#include <cstring>
#include <stb_image.h>
#include <stb_image_write.h>

namespace shadelab {

namespace fs = std::filesystem;

std::string encode_png(const Image& image) {
    std::string png;
    const auto append = [](void* out, void* data, int size) {
        static_cast<std::string*>(out)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4))
        return {};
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
