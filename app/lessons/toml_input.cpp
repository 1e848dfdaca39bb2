#include "lessons/toml_input.h"

#include "core/message_text.h"

namespace shadelab {

namespace {

struct Excess {
    toml::source_position at;
    std::string what;
};

// Scans the text as TOML's lexer would see it: comments and the four kinds of string are
// skipped, and outside them every run of text between two of = , [ ] { } or a line end is a key
// or a value. A value has at most one dot outside strings (1.5, a time's fraction), a key one
// fewer than its parts, so counting the dots of each run bounds every key's parts, whatever else
// the file holds. Invalid TOML is scanned as far as it goes; toml++ then reports it.
class ExcessScanner {
public:
    explicit ExcessScanner(std::string_view text) : text_(text) {}

    std::optional<Excess> scan() {
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (c == '#') skip_comment();
            else if (c == '"' || c == '\'') skip_string(c);
            else if (c == '[' || c == '{') {
                dots_ = 0;
                if (++depth_ > kMaxNesting)
                    return Excess{here(), "lists, inline tables or table headers nested more than " +
                                              std::to_string(kMaxNesting) + " deep (at most " +
                                              std::to_string(kMaxNesting) + " are accepted)"};
                step();
            } else if (c == ']' || c == '}') {
                dots_ = 0;
                if (depth_ > 0) --depth_;
                step();
            } else if (c == '=' || c == ',' || c == '\n') {
                dots_ = 0;
                step();
            } else {
                if (c == '.' && ++dots_ >= kMaxKeyParts)
                    return Excess{here(), "more than " + std::to_string(kMaxKeyParts) +
                                              " parts separated by dots (a key may have at most " +
                                              std::to_string(kMaxKeyParts) + ")"};
                step();
            }
        }
        return std::nullopt;
    }

private:
    bool at(std::string_view what) const { return text_.substr(i_, what.size()) == what; }
    toml::source_position here() const { return {line_, column_}; }

    void step() {
        if (text_[i_] == '\n') {
            ++line_;
            column_ = 1;
        } else if ((static_cast<unsigned char>(text_[i_]) & 0xC0) != 0x80) {
            ++column_;  // columns count characters, not the continuation bytes of UTF-8
        }
        ++i_;
    }
    void step(std::size_t n) {
        for (std::size_t k = 0; k < n && i_ < text_.size(); ++k) step();
    }

    void skip_comment() {
        while (i_ < text_.size() && text_[i_] != '\n') step();
    }

    // From an opening quote to past the closing one. A string on one line also ends at the line's
    // end (an error toml++ reports): the newline is then left to separate what follows.
    void skip_string(char quote) {
        const std::string triple(3, quote);
        const bool escapes = quote == '"';
        if (at(triple)) {
            step(3);
            while (i_ < text_.size() && !at(triple)) step(escapes && text_[i_] == '\\' ? 2 : 1);
            step(3);
            for (int extra = 0; extra < 2 && i_ < text_.size() && text_[i_] == quote; ++extra) step();  // """a""""
            return;
        }
        step();
        while (i_ < text_.size() && text_[i_] != quote && text_[i_] != '\n')
            step(escapes && text_[i_] == '\\' && i_ + 1 < text_.size() && text_[i_ + 1] != '\n' ? 2 : 1);
        if (i_ < text_.size() && text_[i_] == quote) step();
    }

    std::string_view text_;
    std::size_t i_ = 0;
    toml::source_index line_ = 1, column_ = 1;
    std::size_t dots_ = 0, depth_ = 0;
};

}  // namespace

TomlParse parse_toml(std::string_view text, const std::string& file, const InputKind& kind) {
    if (text.size() > kind.max_bytes) return {std::nullopt, "the text is too long: " + more_than_allowed(kind), {1, 1}};
    if (auto excess = ExcessScanner(text).scan()) return {std::nullopt, std::move(excess->what), excess->at};
    try {
        return {toml::parse(text, std::string_view(file)), {}, {}};
    } catch (const toml::parse_error& error) {
        return {std::nullopt, "TOML syntax error: " + escape_controls(error.description()), error.source().begin};
    }
}

}  // namespace shadelab
