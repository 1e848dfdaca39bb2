// One shader stage's GLSL as the driver gets it: the file with each `#include "file"` pasted in and
// the defines after its #version line, and what the text says about itself (the uniforms it
// declares, where a compile error's line really is).
#pragma once
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct ShaderError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// GLSL 330 has no file names in #line, so each file gets a source-string number.
struct ShaderSource {
    std::string text;
    std::vector<std::string> files;  // index = source-string number
};

// defines: complete "#define ..." lines. Throws ShaderError for a file that cannot be read.
ShaderSource load_shader_source(const std::filesystem::path& directory, const std::string& file,
                                const std::string& defines);

// Mesa writes "SOURCE:LINE(COLUMN): error: ..."; the result says "DIRECTORY/FILE:LINE:COLUMN: error: ...".
std::string translate_log(const std::string& log, const ShaderSource& source, const std::filesystem::path& directory);

// "SHADING 2, LIGHTS 1, HEATMAP 1" from "#define ..." lines: which variant, in messages and the code pane.
std::string define_summary(const std::string& defines);

// The names of the `uniform TYPE NAME;` declarations in GLSL text (also `uniform TYPE A, B[2];`),
// comments left out. Uniforms inside a branch the preprocessor drops count as declared too.
std::set<std::string> declared_uniforms(std::string_view glsl);

}  // namespace shadelab
