// Text from a file or the command line, made safe to echo in a message: control bytes and bytes
// that are not UTF-8 would act on the terminal (ESC starts an escape sequence, BEL rings), and a
// long value would bury the message. Every parser's messages show the values they echo through
// shown() or in_quotes().
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace shadelab {

// How many characters of a value a message shows before cutting it with "…".
constexpr std::size_t kShownCharacters = 80;

// Each control character (U+0000..U+001F, U+007F..U+009F) written as an escape: \n, \r, \t, else
// \xHH for a byte or \u0085 for a C1 control; each byte that is not part of valid UTF-8 as \xHH.
// Everything else is kept, so the result is printable and escaping it again changes nothing.
std::string escape_controls(std::string_view text);

// escape_controls(value), cut after kShownCharacters characters with "…".
std::string shown(std::string_view value);

// "'" + shown(value) + "'".
std::string in_quotes(std::string_view value);

}  // namespace shadelab
