#include "render/png_io.h"

#include <cstring>
#include <fstream>
#include <stb_image.h>
#include <stb_image_write.h>
#include <unistd.h>

namespace shadelab {

namespace fs = std::filesystem;

static fs::path temporary_beside(const fs::path& path) {
    return path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(getpid()));
}

static std::optional<std::string> rename_into_place(const fs::path& temporary, const fs::path& path) {
    std::error_code error;
    fs::rename(temporary, path, error);
    if (!error) return std::nullopt;
    const std::string reason = error.message();
    fs::remove(temporary, error);
    return path.string() + ": cannot write: " + reason;
}

std::optional<std::string> write_png(const fs::path& path, const Image& image) {
    const fs::path temporary = temporary_beside(path);
    if (!stbi_write_png(temporary.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        return path.string() + ": cannot write PNG (does the folder exist and is it writable?)";
    }
    return rename_into_place(temporary, path);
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

std::optional<std::string> write_text_file(const fs::path& path, const std::string& text) {
    const fs::path temporary = temporary_beside(path);
    {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            return path.string() + ": cannot write (does the folder exist and is it writable?)";
        }
    }
    return rename_into_place(temporary, path);
}

}  // namespace shadelab
