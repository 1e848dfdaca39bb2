#include "core/message_text.h"

namespace shadelab {

namespace {

std::string two_hex_digits(unsigned value) {
    static constexpr char kDigits[] = "0123456789abcdef";
    return {kDigits[(value >> 4) & 15], kDigits[value & 15]};
}

// The length of the valid UTF-8 sequence at the start of text and its code point, or 0 when the
// first byte does not start one (a stray continuation byte, an overlong form, a surrogate, ...).
std::size_t utf8_sequence(std::string_view text, char32_t& code_point) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(0);
    if (lead < 0x80) {
        code_point = lead;
        return 1;
    }
    std::size_t length = 0;
    char32_t minimum = 0;
    if (lead >= 0xC2 && lead <= 0xDF) length = 2, minimum = 0x80, code_point = lead & 0x1Fu;
    else if (lead >= 0xE0 && lead <= 0xEF) length = 3, minimum = 0x800, code_point = lead & 0x0Fu;
    else if (lead >= 0xF0 && lead <= 0xF4) length = 4, minimum = 0x10000, code_point = lead & 0x07u;
    else return 0;
    if (text.size() < length) return 0;
    for (std::size_t i = 1; i < length; ++i) {
        if ((byte(i) & 0xC0) != 0x80) return 0;
        code_point = (code_point << 6) | (byte(i) & 0x3Fu);
    }
    const bool surrogate = code_point >= 0xD800 && code_point <= 0xDFFF;
    if (code_point < minimum || code_point > 0x10FFFF || surrogate) return 0;
    return length;
}

// The text of one character as a message shows it, and how many bytes of text it took.
std::size_t next_shown(std::string_view text, std::string& out) {
    char32_t code_point = 0;
    const std::size_t length = utf8_sequence(text, code_point);
    if (length == 0) {
        out = "\\x" + two_hex_digits(static_cast<unsigned char>(text[0]));
        return 1;
    }
    if (code_point == '\n') out = "\\n";
    else if (code_point == '\r') out = "\\r";
    else if (code_point == '\t') out = "\\t";
    else if (code_point < 0x20 || code_point == 0x7F) out = "\\x" + two_hex_digits(unsigned(code_point));
    else if (code_point >= 0x80 && code_point <= 0x9F) out = "\\u00" + two_hex_digits(unsigned(code_point));
    else out = std::string(text.substr(0, length));
    return length;
}

std::string escape(std::string_view text, std::size_t max_characters) {
    std::string out, piece;
    std::size_t characters = 0;
    while (!text.empty()) {
        if (characters == max_characters) return out + "…";
        text.remove_prefix(next_shown(text, piece));
        out += piece;
        ++characters;
    }
    return out;
}

}  // namespace

std::string escape_controls(std::string_view text) { return escape(text, std::string_view::npos); }

std::string shown(std::string_view value) { return escape(value, kShownCharacters); }

std::string in_quotes(std::string_view value) { return "'" + shown(value) + "'"; }

}  // namespace shadelab
