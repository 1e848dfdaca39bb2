// GLSL programs loaded from files at run time, with `#include "file"` resolved relative to the
// shader directory and compile errors reported with the file name and line.
#pragma once
#include "render/gl.h"

#include <filesystem>
#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace shadelab {

struct ShaderError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Where the shaders are: $SHADELAB_SHADERS, else next to the executable, else the source tree.
std::filesystem::path find_shader_directory(const std::filesystem::path& override_directory = {});

class ShaderProgram {
public:
    // Throws ShaderError naming the file and line of any compile or link error.
    // defines: "#define ..." lines placed right after each stage's #version line.
    ShaderProgram(const std::filesystem::path& directory, const std::string& vertex_file,
                  const std::string& fragment_file, const std::string& defines = "");
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    void set(const char* name, int value);
    void set(const char* name, bool value) { set(name, value ? 1 : 0); }
    void set(const char* name, float value);
    void set(const char* name, const glm::vec3& value);
    void set(const char* name, const glm::vec4& value);
    void set(const char* name, const glm::mat3& value);
    void set(const char* name, const glm::mat4& value);

private:
    GLint location(const char* name);
    GLuint program_ = 0;
    std::unordered_map<std::string, GLint> locations_;
};

}  // namespace shadelab
