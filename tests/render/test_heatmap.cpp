// The heatmap colours each pixel by the angle between the normal in use and the correct one.
#include "core/colormap.h"
#include "core/picking.h"
#include "core/transforms.h"
#include "headless_gl.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {
constexpr glm::ivec2 kSize{160, 120};

Image render_heatmap(const LabState& s, const Mesh& mesh) {
    auto& gl = test::headless_gl(kSize);
    gl.renderer->set_mesh(mesh);
    Renderer::clear(s.background, kSize);
    gl.renderer->draw_surface(s, Viewport{{0, 0}, kSize}, s.camera);
    return Renderer::read_pixels(kSize);
}
}  // namespace

TEST(Heatmap, TheCorrectTransformIsZeroDegreesEverywhere) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    LabState s;
    s.scale = {2.0f, 0.6f, 1.0f};
    s.show.heatmap = true;
    const Mesh sphere = make_sphere(32);
    const Image image = render_heatmap(s, sphere);
    const glm::vec3 zero = heat_color(0.0f);
    int surface = 0;
    for (int y = 0; y < kSize.y; y += 4)
        for (int x = 0; x < kSize.x; x += 4) {
            if (!make_readout(s, sphere, kSize, glm::ivec2{x, y}).hit) continue;
            ++surface;
            const glm::vec3 got = image.color(x, y);
            EXPECT_LT(glm::length(got - zero), 3.0f / 255.0f) << x << "," << y;
        }
    EXPECT_GT(surface, 100);
}

TEST(Heatmap, TheModelMatrixShowsTheAngleBetweenMnAndTheCorrectNormal) {
    ASSERT_TRUE(test::headless_gl(kSize).renderer);
    LabState s;
    s.scale = {2.0f, 0.6f, 1.0f};
    s.normal_transform = NormalTransform::Model;
    s.show.heatmap = true;
    const Mesh sphere = make_sphere(64);
    const Image image = render_heatmap(s, sphere);
    const glm::mat3 m = glm::mat3(model_matrix(s));
    int checked = 0;
    for (int y = 10; y < kSize.y; y += 9)
        for (int x = 10; x < kSize.x; x += 9) {
            const auto hit = pick(sphere, model_matrix(s), pixel_ray(s.camera, kSize, glm::vec2(x, y)));
            if (!hit) continue;
            const glm::uvec3 t = sphere.triangles[hit->triangle];
            const glm::vec3 n = hit->barycentric.x * sphere.normals[t.x] + hit->barycentric.y * sphere.normals[t.y] +
                                hit->barycentric.z * sphere.normals[t.z];
            const glm::vec3 used = glm::normalize(m * n), correct = glm::normalize(glm::transpose(glm::inverse(m)) * n);
            const float degrees = glm::degrees(std::acos(std::clamp(glm::dot(used, correct), -1.0f, 1.0f)));
            const glm::vec3 expected = heat_color(degrees / kHeatmapMaxDegrees);
            EXPECT_LT(glm::length(image.color(x, y) - expected), 6.0f / 255.0f)
                << x << "," << y << ": " << degrees << " deg";
            ++checked;
        }
    EXPECT_GT(checked, 50);
}
