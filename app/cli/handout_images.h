// The images a lesson's Markdown names, for its handout: a file in the lesson's folder (the same
// rule as its OBJ meshes, lessons/lesson_paths.h), read through the bounded reader and embedded as
// a data: URI, so the handout stays one file that fetches nothing.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

namespace shadelab {

// url as md4c-html writes it in a src (percent-encoded, "&amp;" for "&"). nullopt and problem
// when it cannot be embedded: an address with a scheme or "//" (external), a path outside the
// lesson's folder or missing, an unreadable file, or one that is not a PNG, JPEG, GIF or WebP image.
std::optional<std::string> embed_lesson_image(const std::filesystem::path& lesson_file, const std::string& url,
                                              std::string& problem);

}  // namespace shadelab
