#include "cli/handout_images.h"

#include "cli/html_text.h"
#include "cli/html_urls.h"
#include "core/read_file.h"
#include "lessons/lesson_paths.h"

#include <string_view>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

// The media type of an image file, from its first bytes; nullopt for anything else.
std::optional<std::string> image_type(std::string_view bytes) {
    if (bytes.starts_with("\x89PNG\r\n\x1a\n")) return "image/png";
    if (bytes.starts_with("\xFF\xD8\xFF")) return "image/jpeg";
    if (bytes.starts_with("GIF87a") || bytes.starts_with("GIF89a")) return "image/gif";
    if (bytes.size() >= 12 && bytes.starts_with("RIFF") && bytes.substr(8, 4) == "WEBP") return "image/webp";
    return std::nullopt;
}

bool is_external(const std::string& address) {
    if (address.starts_with("//")) return true;
    const std::size_t colon = address.find(':');
    return colon != std::string::npos && address.find('/') > colon;  // a scheme: before any '/'
}

}  // namespace

std::optional<std::string> embed_lesson_image(const fs::path& lesson_file, const std::string& url,
                                              std::string& problem) {
    const std::string address = decoded_url(url);
    if (is_external(address)) {
        problem = "a handout embeds only image files from the lesson's folder, and fetches nothing";
        return std::nullopt;
    }
    if (auto where = lesson_file_problem(lesson_file, address, "image", "an image file")) {
        problem = "it " + *where;
        return std::nullopt;
    }
    std::string error;
    const auto bytes = read_input_file(lesson_folder(lesson_file) / address, kImageFile, error);
    if (!bytes) {
        problem = error;
        return std::nullopt;
    }
    const auto type = image_type(*bytes);
    if (!type) {
        problem = "it is not a PNG, JPEG, GIF or WebP image";
        return std::nullopt;
    }
    return "data:" + *type + ";base64," + base64_encode(*bytes);
}

}  // namespace shadelab
