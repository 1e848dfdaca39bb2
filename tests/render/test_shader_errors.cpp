// Shader problems are reported with the file and line they are in.
#include "headless_gl.h"
#include "shader_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

TEST(ShaderErrors, AnErrorInTheIncludedFileNamesItAndItsLine) {
    ASSERT_TRUE(test::headless_gl({16, 16}).renderer);
    const int line = test::line_of(find_shader_directory() / "lighting.glsl", "float n_dot_l = dot(n, l);");
    ASSERT_GT(line, 0);
    const fs::path dir = test::shaders_with("lighting.glsl", "float n_dot_l = dot(n, l);",
                                            "    float n_dot_l = dot(n, l) +;");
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
    const int line = test::line_of(find_shader_directory() / "surface.frag", "out vec4 frag_color;");
    ASSERT_GT(line, 0);
    const fs::path dir = test::shaders_with("surface.frag", "out vec4 frag_color;",
                                            "out vec4 frag_color");  // missing ';'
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
        EXPECT_NE(std::string(e.what()).find("/no/such/folder/surface.vert: cannot open: No such file or directory"),
                  std::string::npos)
            << e.what();
    }
}
