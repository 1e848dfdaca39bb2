// The GPU and the CPU reference agree pixel by pixel: for every shading x lighting x viewer x
// space (and normal transform), with one point light, one directional light or four lights of
// every kind and attachment (on the sphere, and on each other built-in mesh with four lights), the
// colour the shaders wrote at a pixel equals the colour core/shading computes at the surface point
// the ray through that pixel hits.
//
// Tolerance: 2/255 per channel for all three shading models. Both sides evaluate the same
// formulas in single precision; the 8-bit quantisation alone accounts for 0.5/255. Pixels whose
// centre lies within a small margin of a triangle edge are skipped: there the ray cast and the
// rasteriser may pick different triangles, which for flat shading means a different colour.
//
// Tangent space (each shading model), and normal maps in all five spaces (with each kind of light,
// on the sphere, the cube and the torus, and with the mistake of skipping T, B, N): the GPU samples
// the same texels with a bilinear sampler that core/normal_map's sample_normal_map matches.
//
// The compare view (CompareAgreement) draws each half with its own state: every pixel is compared
// with the CPU reference of the half it lies in, and the halves must differ where they are compared.
#include "core/compare.h"
#include "core/mesh.h"
#include "core/params.h"
#include "core/picking.h"
#include "core/transforms.h"
#include "headless_gl.h"

#include <gtest/gtest.h>

#include <tuple>

using namespace shadelab;

namespace {

constexpr glm::ivec2 kSize{160, 120};
constexpr float kTolerance = 2.0f / 255.0f;
constexpr float kEdgeMargin = 0.02f;  // in barycentric units
constexpr int kStride = 3;            // test every third pixel in each direction

enum class Lights {
    OnePoint,        // the default light
    OneDirectional,  // the default light made directional
    Four,            // point and directional, on the world, the camera and the object, coloured
};

struct Combination {
    Shading shading;
    Lighting lighting;
    Viewer viewer;
    Space space;
    NormalTransform normal_transform;
    bool mistakes = false;  // both classic mistakes on: h = (l+v)/2, normal not renormalised
    Lights lights = Lights::OnePoint;
    const char* mesh = "sphere";
    const char* normal_map = "none";
    bool map_without_tbn = false;
};

void use_lights(LabState& s, Lights lights) {
    switch (lights) {
        case Lights::OnePoint: return;
        case Lights::OneDirectional: s.lights[0].type = LightType::Directional; return;
        case Lights::Four:
            s.light_count = 4;
            s.lights[1] = Light{LightType::Directional, {-1.0f, 0.5f, 1.0f}, LightAttach::Camera, {0.35f, 0.55f, 1.0f}};
            s.lights[2] = Light{LightType::Point, {0.5f, -1.5f, 1.5f}, LightAttach::Object, {1.0f, 0.6f, 0.25f}};
            s.lights[3] = Light{LightType::Directional, {0.3f, -1.0f, 0.4f}, LightAttach::World, {0.3f, 0.6f, 0.3f}};
            return;
    }
}

// The scene every combination is tested on: a coarse, rotated, nonuniformly scaled mesh (the sphere
// unless the combination names another).
LabState state_of(const Combination& c) {
    LabState s;
    s.mesh = c.mesh;
    s.shading = c.shading;
    s.lighting = c.lighting;
    s.viewer = c.viewer;
    s.space = c.space;
    s.normal_transform = c.normal_transform;
    s.mistake.unnormalized_halfway = s.mistake.no_renormalize = c.mistakes;
    s.normal_map.source = c.normal_map;
    s.normal_map.tiling = 2.0f;  // features a few pixels across at this size, so every filtered texel counts
    s.mistake.map_without_tbn = c.map_without_tbn;
    s.exponent = 24;
    s.blinn_exponent = 96;
    s.tessellation = 16;  // coarse, so the three shading models really differ
    s.scale = {1.2f, 0.8f, 1.0f};
    s.rotate = {20, 35, 0};
    s.camera.eye = {0.4f, 0.3f, 3.2f};
    if (s.mesh == "teapot") s.camera.eye *= 0.7f;  // closer: it covers less of the view than the sphere
    use_lights(s, c.lights);
    return s;
}

std::string name_of(const ::testing::TestParamInfo<Combination>& info) {
    const LabState s = state_of(info.param);
    std::string name;
    for (const char* key : {"shading", "lighting", "viewer", "space", "normal_transform"})
        name += (name.empty() ? "" : "_") + find_param(key)->format(s);
    if (info.param.mistakes) name += "_with_mistakes";
    if (info.param.lights == Lights::OneDirectional) name += "_directional_light";
    if (info.param.lights == Lights::Four) name += "_four_lights";
    if (s.mesh != "sphere") name += "_" + s.mesh;
    if (s.normal_map.source != "none") name += "_" + s.normal_map.source;
    if (s.mistake.map_without_tbn) name += "_without_tbn";
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

std::vector<Combination> all_combinations() {
    std::vector<Combination> all;
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Lighting li : {Lighting::Phong, Lighting::BlinnPhong})
            for (Viewer vi : {Viewer::Infinite, Viewer::Local})
                for (Space sp : {Space::Object, Space::World, Space::Eye, Space::Clip})
                    for (NormalTransform nt :
                         {NormalTransform::InverseTranspose, NormalTransform::Model, NormalTransform::Cofactor})
                        all.push_back({sh, li, vi, sp, nt});
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Space sp : {Space::World, Space::Clip})
            all.push_back({sh, Lighting::BlinnPhong, Viewer::Local, sp, NormalTransform::InverseTranspose, true});
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Lighting li : {Lighting::Phong, Lighting::BlinnPhong})
            for (Viewer vi : {Viewer::Infinite, Viewer::Local})
                for (Space sp : {Space::Object, Space::World, Space::Eye, Space::Clip})
                    for (Lights lights : {Lights::OneDirectional, Lights::Four})
                        all.push_back({sh, li, vi, sp, NormalTransform::InverseTranspose, false, lights});
    for (const char* mesh : {"torus", "cube", "plane", "teapot"})
        for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
            all.push_back({sh, Lighting::BlinnPhong, Viewer::Local, Space::Eye, NormalTransform::InverseTranspose,
                           false, Lights::Four, mesh});
    // Tangent space without a map, with each shading model (flat and Gouraud light as in eye space).
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Viewer vi : {Viewer::Infinite, Viewer::Local})
            all.push_back({sh, Lighting::Phong, vi, Space::Tangent, NormalTransform::InverseTranspose});
    // Normal maps in every space, with one point light, a directional light and four lights; on the
    // cube and the torus too; with the mistake of skipping T, B, N.
    for (const char* map : {"bumps", "bricks", "waves"})
        for (Space sp : {Space::Object, Space::World, Space::Eye, Space::Clip, Space::Tangent})
            for (Lights lights : {Lights::OnePoint, Lights::OneDirectional, Lights::Four})
                all.push_back({Shading::Phong, Lighting::BlinnPhong, Viewer::Local, sp,
                               NormalTransform::InverseTranspose, false, lights, "sphere", map});
    for (const char* mesh : {"cube", "torus"})
        for (Space sp : {Space::Eye, Space::Tangent})
            all.push_back({Shading::Phong, Lighting::Phong, Viewer::Infinite, sp, NormalTransform::InverseTranspose,
                           false, Lights::Four, mesh, "bricks"});
    for (Space sp : {Space::World, Space::Eye})
        all.push_back({Shading::Phong, Lighting::Phong, Viewer::Local, sp, NormalTransform::Model, false,
                       Lights::OnePoint, "sphere", "bumps", true});
    return all;
}

// How far the GPU's pixels are from the CPU reference, where each pixel is compared with the state
// that state_at(x) says drew it.
struct Comparison {
    int compared = 0;
    float worst = 0.0f;
    glm::ivec2 worst_pixel{0};
    // Pixels where the two states' CPU colours differ by more than the tolerance, left and right of
    // the divider.
    int differ_left = 0, differ_right = 0;
};

template <class StateAt>
Comparison compare_with_cpu(const Image& image, const Mesh& mesh, const LabState& s, StateAt state_at) {
    const glm::mat4 model = model_matrix(s);
    Comparison c;
    for (int y = 0; y < kSize.y; y += kStride)
        for (int x = 0; x < kSize.x; x += kStride) {
            const auto hit = pick(mesh, model, pixel_ray(s.camera, kSize, glm::vec2(x, y)));
            if (!hit) continue;
            const glm::vec3 b = hit->barycentric;
            if (std::min({b.x, b.y, b.z}) < kEdgeMargin) continue;
            const auto [drawn_by, other, left] = state_at(x);
            if (!drawn_by) continue;
            const glm::vec3 cpu = make_readout(*drawn_by, mesh, kSize, *hit).sample.color;
            const glm::vec3 delta = glm::abs(cpu - image.color(x, y));
            const float largest = std::max({delta.x, delta.y, delta.z});
            if (largest > c.worst) {
                c.worst = largest;
                c.worst_pixel = {x, y};
            }
            const glm::vec3 between = glm::abs(cpu - make_readout(*other, mesh, kSize, *hit).sample.color);
            if (std::max({between.x, between.y, between.z}) > kTolerance) ++(left ? c.differ_left : c.differ_right);
            ++c.compared;
        }
    return c;
}

// Draws the compare view s (the mesh uploaded already) and compares each pixel with the CPU reference
// of the half it lies in; pixels within a pixel of the divider are skipped.
Comparison draw_and_compare_halves(const LabState& s, const Mesh& mesh) {
    const LabState left = half_state(s, Half::Left), right = half_state(s, Half::Right);
    Renderer::clear(s.background, kSize);
    test::headless_gl(kSize).renderer->draw_surface(s, Viewport{{0, 0}, kSize}, s.camera);
    const Image image = Renderer::read_pixels(kSize);
    const float divider = compare_divider_x(s, Viewport{{0, 0}, kSize}, s.camera);
    return compare_with_cpu(image, mesh, s, [&](int x) {
        const float centre = float(x) + 0.5f;
        if (std::abs(centre - divider) < 1.0f)
            return std::tuple<const LabState*, const LabState*, bool>(nullptr, nullptr, false);
        return centre < divider ? std::tuple(&left, &right, true) : std::tuple(&right, &left, false);
    });
}

std::string worst_text(const Comparison& c) {
    return "worst pixel (" + std::to_string(c.worst_pixel.x) + "," + std::to_string(c.worst_pixel.y) + ") differs by " +
           std::to_string(c.worst * 255.0f) + "/255";
}

}  // namespace

class Agreement : public ::testing::TestWithParam<Combination> {};

TEST_P(Agreement, GpuPixelsMatchTheCpuReference) {
    const LabState s = state_of(GetParam());
    const Mesh mesh = make_builtin_mesh(s.mesh, s.tessellation);
    auto& gl = test::headless_gl(kSize);
    ASSERT_TRUE(gl.renderer);
    gl.renderer->set_mesh(mesh);
    gl.renderer->draw_lit_frame(s, kSize, s.camera, s.background);
    const Image image = Renderer::read_pixels(kSize);
    const Comparison c = compare_with_cpu(image, mesh, s, [&](int) { return std::tuple(&s, &s, false); });
    EXPECT_GT(c.compared, 300) << "too few pixels compared for the test to mean anything";
    EXPECT_LE(c.worst, kTolerance) << worst_text(c);
}

INSTANTIATE_TEST_SUITE_P(EveryCombination, Agreement, ::testing::ValuesIn(all_combinations()), name_of);

// The compare view: each half of the frame that draw_surface draws agrees with the CPU reference of
// its own half_state, for every parameter the halves can differ in, with each shading model. The
// divider goes right of the highlight, then left of it, and there the halves must really differ:
// so drawing either half with the other's state fails.
struct CompareCombination {
    Compare what;
    Shading shading;
};

class CompareAgreement : public ::testing::TestWithParam<CompareCombination> {};

TEST_P(CompareAgreement, EachHalfMatchesItsOwnCpuReference) {
    LabState s = state_of({GetParam().shading, Lighting::Phong, Viewer::Local, Space::Eye,
                           NormalTransform::Model});  // the left half's M⁻ᵀ differs from it
    s.compare.what = GetParam().what;
    if (s.compare.what == Compare::BlinnExponent) s.lighting = Lighting::BlinnPhong;  // else α′ is not used
    if (s.compare.what == Compare::Shading && s.shading == Shading::Gouraud) s.compare.left.shading = Shading::Flat;
    const Mesh mesh = make_builtin_mesh(s.mesh, s.tessellation);
    auto& gl = test::headless_gl(kSize);
    ASSERT_TRUE(gl.renderer);
    gl.renderer->set_mesh(mesh);
    for (const float divider_position : {0.75f, 0.35f}) {
        SCOPED_TRACE("compare.divider=" + std::to_string(divider_position));
        s.compare.divider = divider_position;
        const Comparison c = draw_and_compare_halves(s, mesh);
        EXPECT_GT(c.compared, 300) << "too few pixels compared for the test to mean anything";
        const int differ = divider_position > 0.5f ? c.differ_left : c.differ_right;
        EXPECT_GT(differ, 10) << "the halves hardly differ: the test could not tell them apart";
        EXPECT_LE(c.worst, kTolerance) << worst_text(c);
    }
}

std::vector<CompareCombination> compare_combinations() {
    std::vector<CompareCombination> all;
    for (int what = 1; what < kComparisons; ++what)
        for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) all.push_back({Compare(what), sh});
    return all;
}

std::string compare_name(const ::testing::TestParamInfo<CompareCombination>& info) {
    LabState s;
    s.compare.what = info.param.what;
    s.shading = info.param.shading;
    std::string name = find_param("compare.what")->format(s) + "_" + find_param("shading")->format(s);
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(EveryComparison, CompareAgreement, ::testing::ValuesIn(compare_combinations()), compare_name);

// The shading in three bands (compare.three): each band of the frame draw_surface draws agrees with
// the CPU reference of its own band_state, and differs there from the band it is held against (flat
// from Gouraud, Gouraud and Phong from flat), so a band drawn with another's state fails. Pixels
// within a pixel of a band's edges are skipped.
TEST(CompareAgreement, EachOfTheThreeShadingBandsMatchesItsOwnCpuReference) {
    LabState s = state_of(
        {Shading::Phong, Lighting::Phong, Viewer::Local, Space::Eye, NormalTransform::InverseTranspose});
    s.compare.what = Compare::Shading;
    s.compare.three = true;
    ASSERT_EQ(band_count(s), 3);
    const Mesh mesh = make_builtin_mesh(s.mesh, s.tessellation);
    auto& gl = test::headless_gl(kSize);
    ASSERT_TRUE(gl.renderer);
    gl.renderer->set_mesh(mesh);
    Renderer::clear(s.background, kSize);
    gl.renderer->draw_surface(s, Viewport{{0, 0}, kSize}, s.camera);
    const Image image = Renderer::read_pixels(kSize);
    const std::vector<float> edges = compare_band_edges_x(s, Viewport{{0, 0}, kSize}, s.camera);
    ASSERT_EQ(edges.size(), 2u);
    for (int band = 0; band < 3; ++band) {
        SCOPED_TRACE("band " + std::to_string(band));
        const LabState own = band_state(s, band), other = band_state(s, band == 0 ? 1 : 0);
        const float begin = band == 0 ? 0.0f : edges[std::size_t(band - 1)];
        const float end = band == 2 ? float(kSize.x) : edges[std::size_t(band)];
        const Comparison c = compare_with_cpu(image, mesh, s, [&](int x) {
            const float centre = float(x) + 0.5f;
            if (centre < begin + 1.0f || centre > end - 1.0f)
                return std::tuple<const LabState*, const LabState*, bool>(nullptr, nullptr, false);
            return std::tuple(&own, &other, true);
        });
        EXPECT_GT(c.compared, 50) << "too few pixels compared for the test to mean anything";
        EXPECT_GT(c.differ_left, 10) << "the bands hardly differ: the test could not tell them apart";
        EXPECT_LE(c.worst, kTolerance) << worst_text(c);
    }
}

// compare.what=space with tangent space on the left and eye space on the right, with a normal map
// and four lights: each half matches its own reference. The nonuniform scale makes them differ (the
// eye-space frame is not orthonormal there, the tangent-space one is).
TEST(CompareAgreement, TangentSpaceBesideEyeSpaceWithANormalMap) {
    LabState s = state_of({Shading::Phong, Lighting::Phong, Viewer::Local, Space::Eye,
                           NormalTransform::InverseTranspose, false, Lights::Four, "sphere", "bumps"});
    s.scale = {1.6f, 0.6f, 1.0f};
    s.compare.what = Compare::Space;
    s.compare.left.space = Space::Tangent;
    s.compare.divider = 0.5f;
    const Mesh mesh = make_builtin_mesh(s.mesh, s.tessellation);
    auto& gl = test::headless_gl(kSize);
    ASSERT_TRUE(gl.renderer);
    gl.renderer->set_mesh(mesh);
    ASSERT_EQ(half_state(s, Half::Left).space, Space::Tangent);
    const Comparison c = draw_and_compare_halves(s, mesh);
    EXPECT_GT(c.compared, 300) << "too few pixels compared for the test to mean anything";
    EXPECT_GT(c.differ_left, 10) << "the halves hardly differ: the test could not tell them apart";
    EXPECT_LE(c.worst, kTolerance) << worst_text(c);
}
