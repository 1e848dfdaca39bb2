// Text for HTML documents (the handout): escaping plain text, lesson Markdown as HTML (md4c-html,
// in the same dialect as the panel's ui/markdown_blocks.h, raw HTML shown as text), and base64
// for data: URIs.
#pragma once
#include <string>
#include <string_view>

namespace shadelab {

// & < > " ' as entities: safe in element content and in quoted attributes.
std::string html_escape(std::string_view text);

// CommonMark, raw HTML escaped rather than passed through.
std::string markdown_to_html(std::string_view markdown);

// RFC 4648 base64 with padding.
std::string base64_encode(std::string_view bytes);

}  // namespace shadelab
