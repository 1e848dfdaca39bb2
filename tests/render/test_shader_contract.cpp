// The C++ <-> GLSL contract: the enum values the shaders test reach them as defines made from the
// C++ enums (render/shader_defines.h), with the values C++ has; a shader that misspells one of the
// names, or still writes a number of its own, does not compile.
#include "core/mesh.h"
#include "core/params.h"
#include "headless_gl.h"
#include "render/overlay_mode.h"
#include "render/shader_defines.h"
#include "shader_folder.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <tuple>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

constexpr glm::ivec2 kSize{4, 4};

std::size_t constants_named(const std::string& prefix) {
    std::size_t count = 0;
    for (const ShaderConstant& c : shader_constants()) count += c.name.rfind(prefix, 0) == 0;
    return count;
}

// The value a fragment shader computes for `expression`, through red = expression / 255.
int value_in_a_shader(const fs::path& dir, const std::string& expression) {
    std::ofstream(dir / "probe.vert") << "#version 330 core\n"
                                         "void main() {   // one triangle over the whole viewport\n"
                                         "    gl_Position = vec4(float(gl_VertexID & 1) * 4.0 - 1.0, float(gl_VertexID "
                                         ">> 1) * 4.0 - 1.0, 0.0, 1.0);\n"
                                         "}\n";
    std::ofstream(dir / "probe.frag") << "#version 330 core\n"
                                         "out vec4 frag_color;\n"
                                         "void main() { frag_color = vec4(float("
                                      << expression << ") / 255.0, 0.0, 0.0, 1.0); }\n";
    ShaderProgram probe(dir, "probe.vert", "probe.frag");
    GLuint vertex_array = 0;
    glGenVertexArrays(1, &vertex_array);
    glBindVertexArray(vertex_array);
    glViewport(0, 0, kSize.x, kSize.y);
    glDisable(GL_DEPTH_TEST);
    probe.use();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vertex_array);
    return int(std::lround(Renderer::read_pixel({1, 1}).x * 255.0f));
}

// The ShaderError a renderer on these shaders throws (empty if it compiles).
std::string compile_error(const fs::path& dir) {
    try {
        Renderer renderer(dir);
        renderer.set_mesh(make_sphere(4));
        for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})  // every variant
            for (const bool heatmap : {false, true}) {
                LabState state;
                state.shading = shading;
                state.show.heatmap = heatmap;
                renderer.draw_surface(state, Viewport{{0, 0}, kSize}, state.camera);
            }
    } catch (const ShaderError& e) {
        return e.what();
    }
    return {};
}

}  // namespace

TEST(ShaderContract, EveryEnumValueTheShadersTestHasOneDefine) {
    EXPECT_EQ(constants_named("SHADING_"), find_param("shading")->words.size());
    EXPECT_EQ(constants_named("LIGHTING_"), find_param("lighting")->words.size());
    EXPECT_EQ(constants_named("OVERLAY_MODE_"), 4u);  // headlight, emissive, halo, outline
    std::set<std::string> names;
    for (const ShaderConstant& c : shader_constants()) EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
}

TEST(ShaderContract, AShaderSeesTheValuesOfTheCppEnums) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    const fs::path dir = test::shader_folder(false);
    for (const ShaderConstant& c : shader_constants()) EXPECT_EQ(value_in_a_shader(dir, c.name), c.value) << c.name;
    EXPECT_EQ(value_in_a_shader(dir, "SHADING_PHONG"), int(Shading::Phong));
    EXPECT_EQ(value_in_a_shader(dir, "LIGHTING_BLINN_PHONG"), int(Lighting::BlinnPhong));
    EXPECT_EQ(value_in_a_shader(dir, "OVERLAY_MODE_HALO"), int(OverlayMode::Halo));
    fs::remove_all(dir);
}

TEST(ShaderContract, TheShippedShadersCompileWithTheDefines) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    const fs::path dir = test::shader_folder();
    EXPECT_EQ(compile_error(dir), "");
    fs::remove_all(dir);
}

// Mesa reads an unknown name in an #if as 0, so the loader itself refuses one, naming its line.
TEST(ShaderContract, AMisspeltNameDoesNotCompileAndIsNamed) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    struct Misspelling {
        const char* file;
        const char* right;  // a line of the file that has this
        std::string wrong;  // which is replaced by this
        const char* name;   // the misspelt name in it
    };
    for (const Misspelling& m :
         {Misspelling{"surface.frag", "#if SHADING == SHADING_FLAT", "#if SHADING == SHADING_FLATT", "SHADING_FLATT"},
          Misspelling{"lighting.glsl", "LIGHTING == LIGHTING_PHONG",
                      "    float base = LIGHTING == LIGHTING_PONG ? dot(r, v) : dot(n, h);", "LIGHTING_PONG"}}) {
        const int line = test::line_of(find_shader_directory() / m.file, m.right);
        ASSERT_GT(line, 0) << m.file << " no longer has " << m.right;
        const fs::path dir = test::shaders_with(m.file, m.right, m.wrong);
        const std::string error = compile_error(dir);
        EXPECT_NE(error.find((dir / m.file).string() + ":" + std::to_string(line) + ": '" + m.name + "'"),
                  std::string::npos)
            << error;
        fs::remove_all(dir);
    }
}

TEST(ShaderContract, AShaderThatWritesAnEnumValueItselfDoesNotCompile) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    for (const std::string own : {"const int LIGHTING_PHONG = 0;", "#define SHADING_FLAT 5"}) {
        const fs::path dir = test::shaders_with("lighting.glsl", "uniform float u_exponent;",
                                                own + "\nuniform float u_exponent;");
        const std::string error = compile_error(dir);
        EXPECT_NE(error.find((dir / "lighting.glsl").string() + ":"), std::string::npos) << own << ": " << error;
        fs::remove_all(dir);
    }
}
