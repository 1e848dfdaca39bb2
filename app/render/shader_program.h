// GLSL programs loaded from files at run time, with `#include "file"` resolved relative to the
// shader directory and compile errors reported with the file name and line. Every stage gets the
// shared constants of render/shader_defines.h after its #version line.
#pragma once
#include "render/gl.h"
#include "render/shader_source.h"

#include <filesystem>
#include <glm/glm.hpp>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace shadelab {

// Where the shaders are: $SHADELAB_SHADERS, else next to the executable, else the source tree.
std::filesystem::path find_shader_directory(const std::filesystem::path& override_directory = {});

class ShaderProgram {
public:
    // Throws ShaderError naming the file and line of any compile or link error.
    // defines: "#define ..." lines placed after the shared constants in each stage.
    ShaderProgram(const std::filesystem::path& directory, const std::string& vertex_file,
                  const std::string& fragment_file, const std::string& defines = "");
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    void set(const char* name, int value);
    void set(const char* name, bool value) { set(name, value ? 1 : 0); }
    void set(const char* name, float value);
    void set(const char* name, const glm::vec2& value);
    void set(const char* name, const glm::vec3& value);
    void set(const char* name, const glm::vec4& value);
    void set(const char* name, const glm::mat3& value);
    void set(const char* name, const glm::mat4& value);

    // "surface.vert + surface.frag (SHADING 2, HEATMAP 1)": which program, in messages.
    const std::string& description() const { return description_; }

    // The names set() was given that neither stage declares: a programming error (a misspelling, a
    // uniform renamed or removed in the GLSL), each also warned about once on stderr. A uniform the
    // source declares but the compiler optimised out of this variant is not one.
    const std::set<std::string>& undeclared_uniforms() const { return undeclared_uniforms_; }

private:
    GLint location(const char* name);

    std::string description_;
    GLuint program_ = 0;
    std::set<std::string> declared_uniforms_;
    std::set<std::string> undeclared_uniforms_;
    std::unordered_map<std::string, GLint> locations_;
};

// "DESCRIPTION: NAME" for each undeclared uniform of the programs, for a test to list.
std::vector<std::string> undeclared_uniforms(const std::vector<const ShaderProgram*>& programs);

}  // namespace shadelab
