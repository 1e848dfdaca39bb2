// The overlays: the unit arrow's mesh and placement (no GL), and arrows, lines and the marker
// drawn into the shared headless context and read back.
#include "core/transforms.h"
#include "headless_gl.h"
#include "render/arrow_geometry.h"
#include "render/overlay_renderer.h"

#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <gtest/gtest.h>

using namespace shadelab;

namespace {

constexpr float kEpsilon = 1e-5f;

std::vector<glm::vec3> test_directions() {
    std::vector<glm::vec3> all = {{1, 0, 0},
                                  {-1, 0, 0},
                                  {0, 1, 0},
                                  {0, -1, 0},
                                  {0, 0, 1},
                                  {0, 0, -1},
                                  glm::normalize(glm::vec3(1e-4f, 0, -1)),
                                  glm::normalize(glm::vec3(0, -1e-4f, 1))};
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 6; ++j) {
            const float phi = 0.5236f * float(i) + 0.1f, theta = 0.5236f * float(j) + 0.2f;
            all.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        }
    return all;
}

}  // namespace

TEST(OverlayArrowGeometry, RunsFromTheTailAtZeroToTheTipAtOne) {
    const Mesh mesh = make_unit_arrow().mesh;
    float low = 1e9f, high = -1e9f, widest = 0.0f;
    for (const glm::vec3& p : mesh.positions) {
        low = std::min(low, p.z);
        high = std::max(high, p.z);
        widest = std::max(widest, glm::length(glm::vec2(p)));
    }
    EXPECT_FLOAT_EQ(low, 0.0f);
    EXPECT_FLOAT_EQ(high, 1.0f);
    EXPECT_NEAR(widest, kArrowHeadRadius, kEpsilon);
    for (const glm::vec3& p : mesh.positions) {
        if (p.z == 1.0f) {
            EXPECT_EQ(glm::vec2(p), glm::vec2(0.0f)) << "the tip is on the axis";
        }
    }
}

TEST(OverlayArrowGeometry, EveryNormalIsUnit) {
    const Mesh mesh = make_unit_arrow().mesh;
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, kEpsilon);
}

TEST(OverlayArrowGeometry, TrianglesWindCounterClockwiseFromOutside) {
    const Mesh mesh = make_unit_arrow().mesh;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        const glm::vec3 normals = mesh.normals[t.x] + mesh.normals[t.y] + mesh.normals[t.z];
        EXPECT_GT(glm::length(glm::cross(b - a, c - a)), 0.0f) << "degenerate triangle";
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), normals), 0.0f);
    }
}

// Closed: every edge (by position) is used once in each direction, so the head meets the shaft
// without a gap and back-face culling never shows a hole.
TEST(OverlayArrowGeometry, IsClosed) {
    const Mesh mesh = make_unit_arrow().mesh;
    const auto key = [](glm::vec3 p) {
        return std::array{std::lround(p.x * 1e6f), std::lround(p.y * 1e6f), std::lround(p.z * 1e6f)};
    };
    std::map<std::array<std::array<long, 3>, 2>, int> edges;  // directed edge -> uses
    for (const glm::uvec3& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) ++edges[{key(mesh.positions[t[i]]), key(mesh.positions[t[(i + 1) % 3]])}];
    for (const auto& [edge, uses] : edges) {
        EXPECT_EQ(uses, 1);
        const auto opposite = edges.find({edge[1], edge[0]});
        EXPECT_TRUE(opposite != edges.end() && opposite->second == 1) << "an open edge";
    }
}

TEST(OverlayArrowGeometry, ShaftAndHeadLieEitherSideOfTheHeadBase) {
    const ArrowMesh arrow = make_unit_arrow();
    const float head_base = 1.0f - kArrowHeadLength;
    ASSERT_GT(arrow.shaft_triangles, 0u);
    ASSERT_LT(arrow.shaft_triangles, arrow.mesh.triangles.size());
    for (std::size_t i = 0; i < arrow.mesh.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = arrow.mesh.positions[arrow.mesh.triangles[i][k]];
            if (i < arrow.shaft_triangles) {
                EXPECT_LE(p.z, head_base);
                EXPECT_LE(glm::length(glm::vec2(p)), kArrowShaftRadius + kEpsilon);
            } else {
                EXPECT_GE(p.z, head_base);
            }
        }
}

TEST(OverlayArrowGeometry, FrameAlongMapsZToTheDirectionForEveryDirection) {
    for (const glm::vec3& d : test_directions()) {
        const glm::mat3 frame = frame_along(d);
        const glm::vec3 mapped = frame * glm::vec3(0, 0, 1);
        EXPECT_NEAR(glm::length(mapped - d), 0.0f, kEpsilon) << d.x << " " << d.y << " " << d.z;
        const glm::mat3 should_be_identity = glm::transpose(frame) * frame;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(should_be_identity[i][j], i == j ? 1.0f : 0.0f, kEpsilon);
        EXPECT_NEAR(glm::determinant(frame), 1.0f, kEpsilon) << "right-handed, so windings stay outward";
    }
}

TEST(OverlayArrowGeometry, ModelMatrixPutsTheTipAtOriginPlusLengthAlongTheDirection) {
    const glm::vec3 origin(0.3f, -0.2f, 0.5f);
    for (const glm::vec3& d : test_directions()) {
        const auto model = arrow_model_matrix(origin, 3.0f * d, 0.8f);
        ASSERT_TRUE(model);
        const glm::vec3 tip = glm::vec3(*model * glm::vec4(0, 0, 1, 1));
        EXPECT_NEAR(glm::length(tip - (origin + 0.8f * d)), 0.0f, kEpsilon);
        EXPECT_NEAR(glm::length(glm::vec3(*model * glm::vec4(0, 0, 0, 1)) - origin), 0.0f, kEpsilon);
    }
}

TEST(OverlayArrowGeometry, ShaftIsOnePointFivePercentOfTheLengthButNeverThinnerThanTheMinimum) {
    const auto shaft_radius = [](float length) {
        const glm::mat4 model = *arrow_model_matrix({}, {0, 1, 0}, length);
        return glm::length(glm::vec3(model * glm::vec4(kArrowShaftRadius, 0, 0, 0)));
    };
    EXPECT_NEAR(shaft_radius(1.0f), 0.015f, kEpsilon);
    EXPECT_NEAR(shaft_radius(2.0f), 0.03f, kEpsilon);
    EXPECT_NEAR(shaft_radius(0.05f), kArrowMinShaftRadius, kEpsilon);
}

TEST(OverlayArrowGeometry, ZeroOrNonFiniteArrowsHaveNoModelMatrix) {
    EXPECT_FALSE(arrow_model_matrix({}, glm::vec3(0.0f), 1.0f));
    EXPECT_FALSE(arrow_model_matrix({}, {1, 0, 0}, 0.0f));
    EXPECT_FALSE(arrow_model_matrix({}, {1, 0, 0}, -1.0f));
    EXPECT_FALSE(arrow_model_matrix({}, glm::vec3(std::nanf("")), 1.0f));
}

namespace {

constexpr glm::ivec2 kSize{200, 150};
constexpr glm::vec3 kEye{0.0f, 0.0f, 3.0f};

glm::mat4 view_projection() {
    return glm::perspective(glm::radians(45.0f), float(kSize.x) / float(kSize.y), 0.1f, 100.0f) *
           glm::lookAt(kEye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
}

// The pixel (top row first) that p projects into.
glm::ivec2 pixel_of(glm::vec3 p, const glm::mat4& vp = view_projection()) {
    const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int(std::floor((ndc.x * 0.5f + 0.5f) * float(kSize.x))),
            int(std::floor((0.5f - ndc.y * 0.5f) * float(kSize.y)))};
}

OverlayRenderer* overlays() {
    if (!test::headless_gl(kSize).context) return nullptr;
    static OverlayRenderer renderer(find_shader_directory());
    return &renderer;
}

void clear_to_black() {
    glViewport(0, 0, kSize.x, kSize.y);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

bool all_black(const Image& image) {
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.color(x, y) != glm::vec3(0.0f)) return false;
    return true;
}

const Arrow kRedArrowPointingRight{{-0.6f, 0, 0}, {1, 0, 0}, 1.2f, {1, 0, 0}};
// Lines 1 pixel wide and no outlines, as the pixels these tests expect were drawn.
const OverlayStyle kStyle{kSize, 1.0f, 0.0f, 0.0f, glm::vec3(0.0f)};

}  // namespace

TEST(OverlayDrawing, ArrowPointingRightIsRedOnItsShaftAndBlackFarAway) {
    OverlayRenderer* r = overlays();
    ASSERT_TRUE(r);
    clear_to_black();
    r->draw_arrows({kRedArrowPointingRight}, view_projection(), kEye, kStyle);
    const Image image = Renderer::read_pixels(kSize);
    for (const glm::vec3 p : {glm::vec3(-0.4f, 0, 0), glm::vec3(0, 0, 0), glm::vec3(0.2f, 0, 0)}) {
        const glm::ivec2 at = pixel_of(p);
        const glm::vec3 c = image.color(at.x, at.y);
        EXPECT_GT(c.x, 0.6f) << at.x << "," << at.y;
        EXPECT_LT(std::max(c.y, c.z), 0.05f) << at.x << "," << at.y;
    }
    // The head, near its base, is wider than the shaft: red a few pixels off the axis.
    const glm::ivec2 head = pixel_of({0.35f, 0.04f, 0});
    EXPECT_GT(image.color(head.x, head.y).x, 0.3f);
    const glm::ivec2 beside_shaft = pixel_of({0.0f, 0.04f, 0});
    EXPECT_EQ(image.color(beside_shaft.x, beside_shaft.y), glm::vec3(0.0f));
    EXPECT_EQ(image.color(10, 10), glm::vec3(0.0f));
    EXPECT_EQ(image.color(190, 140), glm::vec3(0.0f));
}

TEST(OverlayDrawing, ZeroDirectionAndEmptyListDrawNothing) {
    OverlayRenderer* r = overlays();
    ASSERT_TRUE(r);
    clear_to_black();
    r->draw_arrows({{{0, 0, 0}, {0, 0, 0}, 1.0f, {1, 1, 1}}}, view_projection(), kEye, kStyle);
    r->draw_arrows({}, view_projection(), kEye, kStyle);
    r->draw_lines({}, view_projection(), kStyle);
    EXPECT_TRUE(all_black(Renderer::read_pixels(kSize)));
}

TEST(OverlayDrawing, HorizontalLineHasItsColourAtItsProjectedPixels) {
    OverlayRenderer* r = overlays();
    ASSERT_TRUE(r);
    clear_to_black();
    const glm::vec3 green(0.0f, 1.0f, 0.0f);
    r->draw_lines({{{-0.8f, 0.3f, 0}, {0.8f, 0.3f, 0}, green}}, view_projection(), kStyle);
    const Image image = Renderer::read_pixels(kSize);
    for (float x = -0.7f; x <= 0.7f; x += 0.1f) {
        const glm::ivec2 at = pixel_of({x, 0.3f, 0});
        glm::vec3 nearest(0.0f);  // the rasteriser may put a 1-pixel line on either adjacent row
        for (int dy = -1; dy <= 1; ++dy) nearest = glm::max(nearest, image.color(at.x, at.y + dy));
        EXPECT_EQ(nearest, green) << "at pixel " << at.x << "," << at.y;
        EXPECT_EQ(image.color(at.x, at.y + 5), glm::vec3(0.0f));
    }
}

// An arrow from the centre of the lab's sphere: inside, the surface hides it, and its x-ray
// shows at 35% brightness; outside it is drawn at full brightness.
TEST(OverlayDrawing, HiddenPartOfAnArrowShowsDimmed) {
    OverlayRenderer* r = overlays();
    ASSERT_TRUE(r);
    auto& gl = test::headless_gl(kSize);
    const LabState state;
    gl.renderer->set_mesh(make_sphere(48));
    gl.renderer->draw_lit_frame(state, kSize, state.camera, state.background);
    const glm::mat4 vp = projection_matrix(state.camera, float(kSize.x) / float(kSize.y)) * view_matrix(state.camera);
    r->draw_arrows({{{0, 0, 0}, {1, 0, 0}, 1.6f, {1, 0, 0}}}, vp, state.camera.eye, kStyle);
    const Image image = Renderer::read_pixels(kSize);
    const glm::ivec2 hidden = pixel_of({0.5f, 0, 0}, vp), shown = pixel_of({1.3f, 0, 0}, vp);
    for (const glm::ivec2 at : {hidden, shown - glm::ivec2(0, 1), shown}) {
        const glm::vec3 c = image.color(at.x, at.y);
        EXPECT_LT(std::max(c.y, c.z), 0.02f) << at.x << "," << at.y;
    }
    const float hidden_red = image.color(hidden.x, hidden.y).x, shown_red = image.color(shown.x, shown.y).x;
    EXPECT_GT(shown_red, 0.75f);
    EXPECT_NEAR(hidden_red / shown_red, 0.35f, 0.05f);
}

TEST(OverlayDrawing, MarkerIsItsColourAtItsCentreWithAFaintHalo) {
    OverlayRenderer* r = overlays();
    ASSERT_TRUE(r);
    clear_to_black();
    const glm::vec3 yellow(1.0f, 0.9f, 0.2f);
    r->draw_marker({0, 0, 0}, 0.2f, yellow, view_projection(), kEye, kStyle);
    const Image image = Renderer::read_pixels(kSize);
    const glm::ivec2 centre = pixel_of({0, 0, 0});
    EXPECT_NEAR(glm::length(image.color(centre.x, centre.y) - yellow), 0.0f, 0.02f);
    const glm::vec3 halo = image.color(pixel_of({0.34f, 0, 0}).x, centre.y);
    EXPECT_GT(halo.x, 0.1f);
    EXPECT_LT(halo.x, 0.6f) << "faint";
    EXPECT_EQ(image.color(pixel_of({0.7f, 0, 0}).x, centre.y), glm::vec3(0.0f));
}

TEST(OverlayDrawing, EveryCallRestoresTheGlState) {
    OverlayRenderer* r = overlays();
    ASSERT_TRUE(r);
    clear_to_black();
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glDepthMask(GL_FALSE);
    glUseProgram(0);
    r->draw_arrows({kRedArrowPointingRight}, view_projection(), kEye, kStyle);
    r->draw_lines({{{0, 0, 0}, {1, 0, 0}, {1, 1, 1}}}, view_projection(), kStyle);
    r->draw_marker({0, 0.5f, 0}, 0.1f, {1, 1, 1}, view_projection(), kEye, kStyle);
    GLint depth_func = 0, blend_src = 0, blend_dst = 0, program = -1;
    GLboolean depth_mask = GL_TRUE;
    glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend_src);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend_dst);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    EXPECT_EQ(depth_func, GL_LEQUAL);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_FALSE(glIsEnabled(GL_CULL_FACE));
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(blend_src, GL_ONE);
    EXPECT_EQ(blend_dst, GL_ONE);
    EXPECT_EQ(depth_mask, GL_FALSE);
    EXPECT_EQ(program, 0);
    glDepthMask(GL_TRUE);  // back to the defaults for the other tests
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDepthFunc(GL_LESS);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
