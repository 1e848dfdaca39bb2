#include "render/shader_listing.h"

#include "core/code_tags.h"

#include <cctype>
#include <map>
#include <sstream>

namespace shadelab {

namespace {

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Evaluates a #if condition: integers, defined names, defined(NAME), ! == != < > <= >= && || ( ).
class Condition {
public:
    Condition(std::string text, const std::map<std::string, long>& defines, std::string where)
        : text_(std::move(text)), defines_(defines), where_(std::move(where)) {}

    long evaluate() {
        const long value = either();
        skip_spaces();
        if (at_ != text_.size()) fail("unexpected '" + text_.substr(at_) + "'");
        return value;
    }

private:
    [[noreturn]] void fail(const std::string& problem) const {
        throw ShaderError(where_ + ": cannot evaluate #if " + text_ + " (" + problem + ")");
    }
    void skip_spaces() {
        while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    }
    bool take(std::string_view op) {
        skip_spaces();
        if (text_.compare(at_, op.size(), op) != 0) return false;
        at_ += op.size();
        return true;
    }
    std::string name() {
        skip_spaces();
        const std::size_t start = at_;
        while (at_ < text_.size() && is_identifier_char(text_[at_])) ++at_;
        return text_.substr(start, at_ - start);
    }
    long either() {
        long value = both();
        while (take("||")) value = both() || value;
        return value;
    }
    long both() {
        long value = comparison();
        while (take("&&")) value = comparison() && value;
        return value;
    }
    long comparison() {
        const long left = unary();
        if (take("==")) return left == unary();
        if (take("!=")) return left != unary();
        if (take("<=")) return left <= unary();
        if (take(">=")) return left >= unary();
        if (take("<")) return left < unary();
        if (take(">")) return left > unary();
        return left;
    }
    long unary() {
        if (take("!")) return !unary();
        if (take("(")) {
            const long value = either();
            if (!take(")")) fail("missing ')'");
            return value;
        }
        const std::string word = name();
        if (word.empty()) fail("expected a name or a number");
        if (std::isdigit(static_cast<unsigned char>(word[0]))) return std::stol(word);
        if (word == "defined") {
            const bool parenthesised = take("(");
            const bool defined = defines_.count(name()) > 0;
            if (parenthesised && !take(")")) fail("missing ')'");
            return defined;
        }
        const auto found = defines_.find(word);
        if (found == defines_.end()) fail("'" + word + "' is not defined");
        return found->second;
    }

    std::string text_;
    const std::map<std::string, long>& defines_;
    std::string where_;
    std::size_t at_ = 0;
};

// One #if ... #endif: whether its enclosing text is kept, whether a branch was taken, and
// whether the current one is.
struct Conditional {
    bool outer_active;
    bool taken;
    bool active;
};

// The directive's word ("if", "line") and the rest, for a line starting with '#'.
bool directive(const std::string& line, std::string& word, std::string& rest) {
    const std::size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line[hash] != '#') return false;
    std::size_t start = line.find_first_not_of(" \t", hash + 1), end = start;
    while (end < line.size() && is_identifier_char(line[end])) ++end;
    word = start == std::string::npos ? "" : line.substr(start, end - start);
    rest = end < line.size() ? line.substr(end) : "";
    if (const std::size_t comment = rest.find("//"); comment != std::string::npos) rest.erase(comment);
    return true;
}

// FILE:NAME for a line that ends in //@NAME (spaces after it allowed), else empty.
std::string line_tag(const std::string& file, const std::string& text) {
    const std::size_t marker = text.rfind(kCodeTagMarker);
    if (marker == std::string::npos) return {};
    const std::size_t start = marker + kCodeTagMarker.size();
    std::size_t end = start;
    while (end < text.size() && is_identifier_char(text[end])) ++end;
    if (end == start || text.find_first_not_of(" \t\r", end) != std::string::npos) return {};
    return file + ":" + text.substr(start, end - start);
}

}  // namespace

std::vector<ListingLine> resolve_listing(const ShaderSource& source) {
    std::vector<ListingLine> lines;
    std::map<std::string, long> defines;
    std::vector<Conditional> open;
    std::size_t file = 0;
    int line_number = 1;
    bool after_version = false;  // the loader's defines follow #version up to its first #line
    std::istringstream text(source.text);
    for (std::string line; std::getline(text, line);) {
        const std::string file_name = file < source.files.size() ? source.files[file] : "?";
        const std::string where = (after_version ? source.files.front() : file_name) + ":" +
                                  std::to_string(line_number);
        const bool active = open.empty() || open.back().active;
        std::string word, rest;
        if (directive(line, word, rest)) {
            if (word == "line") {
                std::istringstream numbers(rest);
                numbers >> line_number >> file;
                after_version = false;
                continue;
            }
            if (word == "if" || word == "ifdef" || word == "ifndef") {
                bool value = false;
                if (active) {
                    std::istringstream names(rest);
                    std::string name;
                    names >> name;
                    value = word == "if"      ? Condition(rest, defines, where).evaluate() != 0
                            : word == "ifdef" ? defines.count(name) > 0
                                              : defines.count(name) == 0;
                }
                open.push_back({active, value, value});
                ++line_number;
                continue;
            }
            if (word == "elif" || word == "else" || word == "endif") {
                if (open.empty()) throw ShaderError(where + ": #" + word + " without #if");
                Conditional& c = open.back();
                if (word == "endif") open.pop_back();
                else if (word == "else") c.active = c.outer_active && !c.taken;
                else c.active = c.outer_active && !c.taken && Condition(rest, defines, where).evaluate() != 0;
                if (word != "endif") c.taken = c.taken || c.active;
                ++line_number;
                continue;
            }
            if (active && word == "define") {
                std::istringstream parts(rest);
                std::string name;
                long value = 1;
                parts >> name;
                if (!(parts >> value)) value = 1;
                defines[name] = value;
            }
            if (active && word == "undef") {
                std::istringstream parts(rest);
                std::string name;
                parts >> name;
                defines.erase(name);
            }
        }
        if (active) {
            const std::string shown_file = after_version ? "" : file_name;
            lines.push_back({shown_file, after_version ? 0 : line_number, line, line_tag(file_name, line)});
        }
        if (word == "version") after_version = true;
        ++line_number;
    }
    if (!open.empty()) throw ShaderError(source.files.front() + ": #if without #endif");
    return lines;
}

std::string listing_text(const std::vector<ListingLine>& lines) {
    std::string text;
    for (const ListingLine& l : lines) text += l.text + "\n";
    return text;
}

}  // namespace shadelab
