// The addresses a handout keeps. A lesson's Markdown may link anywhere and name any image, but a
// handout is one self-contained page that runs nothing and fetches nothing: a link stays only if
// it goes to an http, https or mailto address or to a #fragment of the page (javascript:,
// vbscript:, data: and the rest lose their address and become plain text), and an image stays
// only if it can be embedded, as a data: URI, from a file of the lesson (an external image,
// https://... or //..., is dropped). Each link or image taken out is one note.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// Whether a link may go to url (as written in an href: "&amp;" for "&").
bool is_allowed_link(std::string_view url);

// An image as an embeddable data: URI from its address in the Markdown (as written in a src:
// percent-encoded, "&amp;" for "&"); or nullopt and why not, in problem.
using ImageEmbedder = std::function<std::optional<std::string>(const std::string& url, std::string& problem)>;

// md4c-html's output (html_text.h markdown_to_html) with each link that is not allowed made inert
// (the <a> keeps its text, not its href) and each image's src replaced by what embed gives, or the
// image taken out. md4c-html escapes every '<' of the text, so each tag in its output is its own.
// One line in notes for each link and image taken out: "the link 'javascript:...' is not kept (...)".
std::string filter_urls(std::string_view html, const ImageEmbedder& embed, std::vector<std::string>& notes);

// "%41" -> "A", "&amp;" -> "&": an address as written in an attribute, as the text it stands for.
std::string decoded_url(std::string_view url);

}  // namespace shadelab
