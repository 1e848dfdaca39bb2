#include "render/shader_program.h"

#include "core/read_file.h"

#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <sstream>
#include <unistd.h>
#include <vector>

#ifndef SHADELAB_SOURCE_SHADER_DIR
#error "the build defines SHADELAB_SOURCE_SHADER_DIR"
#endif

namespace shadelab {

namespace fs = std::filesystem;

fs::path find_shader_directory(const fs::path& override_directory) {
    if (!override_directory.empty()) return override_directory;
    if (const char* env = std::getenv("SHADELAB_SHADERS"); env && *env) return env;
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error && fs::exists(exe.parent_path() / "shaders" / "lighting.glsl")) return exe.parent_path() / "shaders";
    return SHADELAB_SOURCE_SHADER_DIR;
}

static std::string read_file(const fs::path& path) {
    std::string error;
    const auto text = read_whole_file(path, "a shader file", error);
    if (!text) throw ShaderError(error + " (shader file)");
    return *text;
}

// GLSL 330 has no file names in #line, so each file gets a source-string number; errors
// ("0:12(3): error: ...") are translated back to "file:line: error: ...".
struct Source {
    std::string text;
    std::vector<std::string> files;   // index = source-string number
};

// The file name of an `#include "file"` line, or empty.
static std::string included_file(const std::string& line) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, 8, "#include") != 0) return {};
    const auto open = line.find('"', start + 8), close = line.rfind('"');
    return open != std::string::npos && close > open + 1 ? line.substr(open + 1, close - open - 1) : std::string{};
}

static Source load_source(const fs::path& directory, const std::string& file, const std::string& defines) {
    Source source;
    source.files.push_back(file);
    std::istringstream lines(read_file(directory / file));
    int line_number = 0;
    for (std::string line; std::getline(lines, line);) {
        ++line_number;
        if (const std::string included = included_file(line); !included.empty()) {
            source.files.push_back(included);
            source.text += "#line 1 " + std::to_string(source.files.size() - 1) + "\n";
            source.text += read_file(directory / included) + "\n";
            source.text += "#line " + std::to_string(line_number + 1) + " 0\n";
        } else {
            source.text += line + "\n";
            if (line.rfind("#version", 0) == 0 && !defines.empty())
                source.text += defines + "#line " + std::to_string(line_number + 1) + " 0\n";
        }
    }
    return source;
}

// Mesa writes "SOURCE:LINE(COLUMN): error: ..."; the result says "FILE:LINE:COLUMN: error: ...".
static std::string translate_log(const std::string& log, const Source& source, const fs::path& directory) {
    std::string out;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) {
        unsigned index = 0, line_number = 0, column = 0;
        int consumed = 0;
        if (std::sscanf(line.c_str(), "%u:%u(%u)%n", &index, &line_number, &column, &consumed) == 3) {
            const std::string file = index < source.files.size() ? source.files[index] : "?";
            line = (directory / file).string() + ":" + std::to_string(line_number) + ":" + std::to_string(column) + ":" +
                   line.substr(std::size_t(consumed));
        }
        out += line + "\n";
    }
    return out;
}

static GLuint compile(GLenum stage, const fs::path& directory, const std::string& file, const std::string& defines) {
    const Source source = load_source(directory, file, defines);
    const GLuint shader = glCreateShader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw ShaderError("shader compile error in " + (directory / file).string() + ":\n" +
                          translate_log(log.c_str(), source, directory));
    }
    return shader;
}

ShaderProgram::ShaderProgram(const fs::path& directory, const std::string& vertex_file,
                             const std::string& fragment_file, const std::string& defines) {
    const GLuint vertex = compile(GL_VERTEX_SHADER, directory, vertex_file, defines);
    GLuint fragment = 0;
    try {
        fragment = compile(GL_FRAGMENT_SHADER, directory, fragment_file, defines);
    } catch (...) {
        glDeleteShader(vertex);
        throw;
    }
    program_ = glCreateProgram();
    glAttachShader(program_, vertex);
    glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program_, length, nullptr, log.data());
        glDeleteProgram(program_);
        throw ShaderError("shader link error (" + vertex_file + " + " + fragment_file + "): " + log.c_str());
    }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

GLint ShaderProgram::location(const char* name) {
    const auto found = locations_.find(name);
    if (found != locations_.end()) return found->second;
    const GLint where = glGetUniformLocation(program_, name);
    locations_.emplace(name, where);
    return where;
}

void ShaderProgram::set(const char* name, int value) { glUniform1i(location(name), value); }
void ShaderProgram::set(const char* name, float value) { glUniform1f(location(name), value); }
void ShaderProgram::set(const char* name, const glm::vec3& v) { glUniform3fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec4& v) { glUniform4fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::mat3& m) {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void ShaderProgram::set(const char* name, const glm::mat4& m) {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace shadelab
