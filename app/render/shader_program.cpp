#include "render/shader_program.h"

#include "render/shader_source.h"

#include <glm/gtc/type_ptr.hpp>
#include <iostream>
#include <optional>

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

namespace {

// Shaders and programs report the same way: glGet{Shader,Program}iv and glGet{Shader,Program}InfoLog.
struct LogQueries {
    PFNGLGETSHADERIVPROC get_parameter;
    PFNGLGETSHADERINFOLOGPROC get_log;
    GLenum status;  // GL_COMPILE_STATUS or GL_LINK_STATUS
};

// The info log when compiling or linking failed, else nothing.
std::optional<std::string> failure_log(GLuint object, const LogQueries& q) {
    GLint ok = 0;
    q.get_parameter(object, q.status, &ok);
    if (ok) return std::nullopt;
    GLint length = 0;
    q.get_parameter(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    q.get_log(object, length, nullptr, log.data());
    return std::string(log.c_str());  // up to the terminating NUL
}

GLuint compile(GLenum stage, const fs::path& directory, const std::string& file, const ShaderSource& source) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    if (const auto log = failure_log(shader, {glGetShaderiv, glGetShaderInfoLog, GL_COMPILE_STATUS})) {
        glDeleteShader(shader);
        throw ShaderError("shader compile error in " + (directory / file).string() + ":\n" +
                          translate_log(*log, source, directory));
    }
    return shader;
}

// "surface.vert + surface.frag (SHADING 2, HEATMAP 1)" from the files and the "#define ..." lines.
std::string describe(const std::string& vertex_file, const std::string& fragment_file, const std::string& defines) {
    const std::string names = define_summary(defines);
    return vertex_file + " + " + fragment_file + (names.empty() ? "" : " (" + names + ")");
}

}  // namespace

ShaderProgram::ShaderProgram(const fs::path& directory, const std::string& vertex_file,
                             const std::string& fragment_file, const std::string& defines)
    : description_(describe(vertex_file, fragment_file, defines)) {
    const ShaderSource vertex_source = load_shader_source(directory, vertex_file, defines);
    const ShaderSource fragment_source = load_shader_source(directory, fragment_file, defines);
    declared_uniforms_ = declared_uniforms(vertex_source.text);
    declared_uniforms_.merge(declared_uniforms(fragment_source.text));

    const GLuint vertex = compile(GL_VERTEX_SHADER, directory, vertex_file, vertex_source);
    GLuint fragment = 0;
    try {
        fragment = compile(GL_FRAGMENT_SHADER, directory, fragment_file, fragment_source);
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
    if (const auto log = failure_log(program_, {glGetProgramiv, glGetProgramInfoLog, GL_LINK_STATUS})) {
        glDeleteProgram(program_);
        throw ShaderError("shader link error (" + description_ + "): " + *log);
    }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

// A location of -1 (glUniform then does nothing) has two causes that the linked program cannot tell
// apart, since it only knows the uniforms that survived optimisation: a uniform this variant does
// not use (u_eye for the infinite viewer), which is fine, and a name no stage declares, which
// is a mistake. So the declarations are read from the source text as it was compiled.
GLint ShaderProgram::location(const char* name) {
    const auto found = locations_.find(name);
    if (found != locations_.end()) return found->second;
    const GLint where = glGetUniformLocation(program_, name);
    locations_.emplace(name, where);
    const std::string declared = std::string(name).substr(0, std::string(name).find('['));  // "u_x[2]": u_x
    if (where == -1 && !declared_uniforms_.count(declared)) {
        undeclared_uniforms_.insert(name);
        std::cerr << "shadelab: warning: " << description_ << ": uniform '" << name
                  << "' is set but neither shader declares it\n";
    }
    return where;
}

void ShaderProgram::set(const char* name, int value) { glUniform1i(location(name), value); }
void ShaderProgram::set(const char* name, float value) { glUniform1f(location(name), value); }
void ShaderProgram::set(const char* name, const glm::vec2& v) { glUniform2fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec3& v) { glUniform3fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec4& v) { glUniform4fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::mat3& m) {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void ShaderProgram::set(const char* name, const glm::mat4& m) {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

std::vector<std::string> undeclared_uniforms(const std::vector<const ShaderProgram*>& programs) {
    std::vector<std::string> found;
    for (const ShaderProgram* program : programs)
        for (const std::string& name : program->undeclared_uniforms())
            found.push_back(program->description() + ": " + name);
    return found;
}

}  // namespace shadelab
