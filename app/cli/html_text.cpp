#include "cli/html_text.h"

#include "ui/markdown_blocks.h"

#include <algorithm>
#include <climits>
#include <md4c-html.h>

namespace shadelab {

std::string html_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string markdown_to_html(std::string_view markdown) {
    // The lesson dialect (ui/markdown_blocks.h), so the handout shows what the lesson pane shows.
    std::string html;
    const auto append = [](const MD_CHAR* text, MD_SIZE size, void* out) {
        static_cast<std::string*>(out)->append(text, size);
    };
    const auto size = MD_SIZE(std::min<std::size_t>(markdown.size(), UINT_MAX));
    if (md_html(markdown.data(), size, append, &html, lesson_markdown_flags(), MD_HTML_FLAG_SKIP_UTF8_BOM) != 0)
        return "<p>" + html_escape(markdown) + "</p>\n";  // out of memory: the text at least
    return html;
}

std::string base64_encode(std::string_view bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned triple = unsigned((unsigned char)bytes[i]) << 16 | unsigned((unsigned char)bytes[i + 1]) << 8 |
                                unsigned((unsigned char)bytes[i + 2]);
        out += kAlphabet[(triple >> 18) & 63];
        out += kAlphabet[(triple >> 12) & 63];
        out += kAlphabet[(triple >> 6) & 63];
        out += kAlphabet[triple & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        unsigned triple = unsigned((unsigned char)bytes[i]) << 16;
        if (rest == 2) triple |= unsigned((unsigned char)bytes[i + 1]) << 8;
        out += kAlphabet[(triple >> 18) & 63];
        out += kAlphabet[(triple >> 12) & 63];
        out += rest == 2 ? kAlphabet[(triple >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

}  // namespace shadelab
