#include "render/shader_source.h"

#include "core/read_file.h"
#include "render/shader_defines.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

std::string read_shader_file(const fs::path& path) {
    std::string error;
    const auto text = read_input_file(path, kShaderFile, error);
    if (!text) throw ShaderError(error + " (shader file)");
    return *text;
}

// The file name of an `#include "file"` line, or empty.
std::string included_file(const std::string& line) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, 8, "#include") != 0) return {};
    const auto open = line.find('"', start + 8), close = line.rfind('"');
    return open != std::string::npos && close > open + 1 ? line.substr(open + 1, close - open - 1) : std::string{};
}

// The text with each comment replaced by a space; the line breaks inside /* */ are kept, so
// line numbers stay right.
std::string without_comments(std::string_view glsl) {
    std::string out;
    for (std::size_t i = 0; i < glsl.size(); ++i) {
        if (glsl.compare(i, 2, "//") == 0) {
            i = std::min(glsl.find('\n', i), glsl.size()) - 1;
            out += ' ';
        } else if (glsl.compare(i, 2, "/*") == 0) {
            const std::size_t end = std::min(glsl.find("*/", i + 2), glsl.size() - 2);
            out += ' ';
            out.append(
                std::size_t(std::count(glsl.begin() + std::ptrdiff_t(i), glsl.begin() + std::ptrdiff_t(end), '\n')),
                '\n');
            i = end + 1;
        } else {
            out += glsl[i];
        }
    }
    return out;
}

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The identifiers in a line of GLSL (a word that starts with a digit is a number).
std::vector<std::string> identifiers_in(const std::string& line) {
    std::vector<std::string> names;
    for (std::size_t start = 0; start < line.size();) {
        std::size_t end = start;
        while (end < line.size() && is_identifier_char(line[end])) ++end;
        if (end == start) {
            ++start;
            continue;
        }
        if (!std::isdigit(static_cast<unsigned char>(line[start]))) names.push_back(line.substr(start, end - start));
        start = end;
    }
    return names;
}

// A shader file's text, refused (with its line) if it names a shared constant that does not exist.
std::string read_checked_shader(const fs::path& path) {
    std::string text = read_shader_file(path);
    std::istringstream lines(without_comments(text));
    int line_number = 0;
    for (std::string line; std::getline(lines, line);) {
        ++line_number;
        for (const std::string& name : identifiers_in(line))
            if (const auto problem = misnamed_constant(name))
                throw ShaderError(path.string() + ":" + std::to_string(line_number) + ": " + *problem);
    }
    return text;
}

// The name a declarator declares: its last identifier before any array size or initialiser
// ("highp vec3 u_light" -> u_light, "u_weights[4]" -> u_weights).
std::string declared_name(std::string_view declarator) {
    declarator = declarator.substr(0, declarator.find_first_of("[="));
    std::size_t end = declarator.size();
    while (end > 0 && !is_identifier_char(declarator[end - 1])) --end;
    std::size_t start = end;
    while (start > 0 && is_identifier_char(declarator[start - 1])) --start;
    return std::string(declarator.substr(start, end - start));
}

}  // namespace

ShaderSource load_shader_source(const fs::path& directory, const std::string& file, const std::string& defines) {
    ShaderSource source;
    source.files.push_back(file);
    std::istringstream lines(read_checked_shader(directory / file));
    int line_number = 0;
    for (std::string line; std::getline(lines, line);) {
        ++line_number;
        if (const std::string included = included_file(line); !included.empty()) {
            source.files.push_back(included);
            source.text += "#line 1 " + std::to_string(source.files.size() - 1) + "\n";
            source.text += read_checked_shader(directory / included) + "\n";
            source.text += "#line " + std::to_string(line_number + 1) + " 0\n";
        } else {
            source.text += line + "\n";
            if (line.rfind("#version", 0) == 0)
                source.text += shader_defines() + defines + "#line " + std::to_string(line_number + 1) + " 0\n";
        }
    }
    return source;
}

std::string translate_log(const std::string& log, const ShaderSource& source, const fs::path& directory) {
    std::string out;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) {
        unsigned index = 0, line_number = 0, column = 0;
        int consumed = 0;
        if (std::sscanf(line.c_str(), "%u:%u(%u)%n", &index, &line_number, &column, &consumed) == 3) {
            const std::string file = index < source.files.size() ? source.files[index] : "?";
            line = (directory / file).string() + ":" + std::to_string(line_number) + ":" + std::to_string(column) +
                   line.substr(std::size_t(consumed));  // the rest starts ": error: ..."
        }
        out += line + "\n";
    }
    return out;
}

std::string define_summary(const std::string& defines) {
    std::string names;
    std::istringstream lines(defines);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("#define ", 0) == 0) names += (names.empty() ? "" : ", ") + line.substr(8);
    return names;
}

std::set<std::string> declared_uniforms(std::string_view glsl) {
    const std::string text = without_comments(glsl);
    std::set<std::string> names;
    for (std::size_t at = text.find("uniform"); at != std::string::npos; at = text.find("uniform", at + 1)) {
        const std::size_t after = at + 7;
        const bool whole_word = (at == 0 || !is_identifier_char(text[at - 1])) && after < text.size() &&
                                std::isspace(static_cast<unsigned char>(text[after]));
        if (!whole_word) continue;
        const std::size_t end = text.find_first_of(";{", after);  // a uniform block ("{") declares no plain uniform
        if (end == std::string::npos || text[end] != ';') continue;
        std::string_view declarators(text.data() + after, end - after);
        while (true) {
            const std::size_t comma = declarators.find(',');
            std::string name = declared_name(declarators.substr(0, comma));
            if (!name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]))) names.insert(std::move(name));
            if (comma == std::string_view::npos) break;
            declarators.remove_prefix(comma + 1);
        }
    }
    return names;
}

}  // namespace shadelab
