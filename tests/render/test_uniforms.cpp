// Setting a uniform that no shader of the program declares is a programming error, caught here:
// every program variant is drawn with every overlay, and none may have been given such a name. A
// uniform that is declared but unused in a variant (optimised out by the compiler) is fine.
#include "core/mesh.h"
#include "headless_gl.h"
#include "render/overlay_renderer.h"
#include "shader_folder.h"

#include <gtest/gtest.h>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

constexpr glm::ivec2 kSize{64, 48};

std::string listed(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& name : names) list += "\n  " + name;
    return list;
}

std::size_t count_of(const std::string& text, const std::string& needle) {
    std::size_t count = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++count;
    return count;
}

}  // namespace

TEST(Uniforms, EveryProgramAndEveryOverlaySetsOnlyDeclaredUniforms) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    Renderer renderer(find_shader_directory());
    renderer.set_mesh(make_sphere(8));
    const Viewport view{{0, 0}, kSize};
    for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (const bool heatmap : {false, true})
            for (const Compare compare : {Compare::Off, Compare::NormalTransform}) {
                LabState state;
                state.shading = shading;
                state.show.heatmap = heatmap;
                state.compare.what = compare;
                state.normal_transform = NormalTransform::Model;
                state.light_count = kMaxLights;  // every element of the light arrays is set
                Renderer::clear(state.background, kSize);
                renderer.draw_surface(state, view, state.camera);
                renderer.draw_lit_frame(state, kSize, state.camera, state.background);
            }
    EXPECT_TRUE(renderer.undeclared_uniforms().empty()) << listed(renderer.undeclared_uniforms());

    OverlayRenderer overlays(find_shader_directory());
    const glm::vec3 eye(0.0f, 0.0f, 3.0f);
    const glm::mat4 view_projection = glm::mat4(1.0f);
    const OverlayStyle style{kSize};
    overlays.draw_arrows({{glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f), 0.5f, glm::vec3(1.0f)}}, view_projection, eye,
                         style);  // the outlines, then the arrows
    overlays.draw_lines({{glm::vec3(0.0f), glm::vec3(0.5f), glm::vec3(1.0f)}}, view_projection, style);
    overlays.draw_marker(glm::vec3(0.0f), 0.1f, glm::vec3(1.0f), view_projection, eye,
                         style);  // the sphere, then its halo
    EXPECT_TRUE(overlays.undeclared_uniforms().empty()) << listed(overlays.undeclared_uniforms());
}

TEST(Uniforms, AMisspeltNameIsReportedOnceAndAnUnusedDeclaredOneIsNot) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    const fs::path dir = test::shader_folder(false);
    std::ofstream(dir / "probe.vert") << "#version 330 core\n"
                                         "uniform float u_unused;   // declared, never used: optimised out\n"
                                         "uniform vec3 u_offset;\n"
                                         "void main() { gl_Position = vec4(u_offset, 1.0); }\n";
    std::ofstream(dir / "probe.frag")
        << "#version 330 core\nout vec4 frag_color;\nvoid main() { frag_color = vec4(1.0); }\n";
    ShaderProgram probe(dir, "probe.vert", "probe.frag");
    probe.use();
    testing::internal::CaptureStderr();
    probe.set("u_offset", glm::vec3(0.0f));
    probe.set("u_unused", 1.0f);
    probe.set("u_ofset", glm::vec3(0.0f));
    probe.set("u_ofset", glm::vec3(1.0f));
    const std::string warnings = testing::internal::GetCapturedStderr();
    EXPECT_EQ(probe.undeclared_uniforms(), std::set<std::string>{"u_ofset"});
    EXPECT_EQ(count_of(warnings, "u_ofset"), 1u) << warnings;
    EXPECT_NE(warnings.find("probe.vert + probe.frag"), std::string::npos) << "names the program: " << warnings;
    EXPECT_EQ(count_of(warnings, "\n"), 1u) << "one warning in all: " << warnings;
    fs::remove_all(dir);
}

TEST(Uniforms, DeclarationsAreReadFromTheSourceText) {
    EXPECT_EQ(declared_uniforms("uniform mat4 u_model;\n"
                                "uniform highp vec3 u_a, u_b[2];  // uniform float u_in_a_comment;\n"
                                "/* uniform float u_in_a_block_comment; */\n"
                                "uniform  bool\tu_spaced ;\n"
                                "uniform Lights { vec3 u_in_a_block; } lights;\n"
                                "in vec3 uniformity;  float not_uniform_x;\n"),
              (std::set<std::string>{"u_model", "u_a", "u_b", "u_spaced"}));
}
