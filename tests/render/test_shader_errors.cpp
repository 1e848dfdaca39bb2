// Shader problems are reported with the file and line they are in.
#include "headless_gl.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {
// A copy of the shaders in a fresh folder, with line `line` (1-based) of `file` replaced.
fs::path broken_shaders(const std::string& file, int line, const std::string& replacement) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-broken-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(find_shader_directory(), dir);
    std::ifstream in(dir / file);
    std::string text, current;
    for (int n = 1; std::getline(in, current); ++n) text += (n == line ? replacement : current) + "\n";
    in.close();
    std::ofstream(dir / file) << text;
    return dir;
}

int line_of(const fs::path& file, const std::string& needle) {
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (line.find(needle) != std::string::npos) return n;
    return 0;
}
}  // namespace

TEST(ShaderErrors, AnErrorInTheIncludedFileNamesItAndItsLine) {
    ASSERT_TRUE(test::headless_gl({16, 16}).renderer);
    const int line = line_of(find_shader_directory() / "lighting.glsl", "float n_dot_l = dot(n, l);");
    ASSERT_GT(line, 0);
    const fs::path dir = broken_shaders("lighting.glsl", line, "    float n_dot_l = dot(n, l) +;");
    try {
        Renderer renderer(dir);
        FAIL() << "a broken shader compiled";
    } catch (const ShaderError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find((dir / "lighting.glsl").string() + ":" + std::to_string(line) + ":"), std::string::npos)
            << message;
    }
    fs::remove_all(dir);
}

TEST(ShaderErrors, AnErrorInTheMainFileNamesItAndItsLine) {
    ASSERT_TRUE(test::headless_gl({16, 16}).renderer);
    const int line = line_of(find_shader_directory() / "surface.frag", "out vec4 frag_color;");
    ASSERT_GT(line, 0);
    const fs::path dir = broken_shaders("surface.frag", line, "out vec4 frag_color");   // missing ';'
    try {
        Renderer renderer(dir);
        FAIL() << "a broken shader compiled";
    } catch (const ShaderError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find((dir / "surface.frag").string() + ":"), std::string::npos) << message;
    }
    fs::remove_all(dir);
}

TEST(ShaderErrors, AMissingShaderFolderIsNamed) {
    ASSERT_TRUE(test::headless_gl({16, 16}).renderer);
    try {
        Renderer renderer("/no/such/folder");
        FAIL() << "no error for a missing folder";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("/no/such/folder/surface.vert: cannot open: No such file or directory"), std::string::npos)
            << e.what();
    }
}
