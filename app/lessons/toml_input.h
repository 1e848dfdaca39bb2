// TOML text that anyone may have written, handed to toml++ only once it is known to be safe.
// toml++ walks the tables it builds recursively, so a dotted key of thousands of parts
// (a.a.a.a... = 1) overflows the stack inside it, and so would every reader that walks the tables
// after it. A short scan first bounds what makes tables deep: the parts of a key and how deeply
// lists and inline tables nest. Every table is then at most about
// kMaxKeyParts * (kMaxNesting + 2) deep, which any recursion over it can afford.
#pragma once
#include "core/read_file.h"

#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

constexpr std::size_t kMaxKeyParts = 16;  // a.b.c has 3; the lesson format needs at most 4
constexpr std::size_t kMaxNesting = 16;   // [ ] and { } inside each other, table headers included

struct TomlParse {
    std::optional<toml::table> table;  // set when the text is safe and valid TOML
    std::string error;                 // else what is wrong, without the place ("TOML syntax error: ...")
    toml::source_position at;          // and where (line and column from 1)
};

// Never throws. kind gives the largest text accepted (the limit of its file).
TomlParse parse_toml(std::string_view text, const std::string& file, const InputKind& kind);

}  // namespace shadelab
