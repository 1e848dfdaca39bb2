// Object, world and eye space give the same lighting under similarity transforms, and differ
// exactly where app/README.md says they must.
#include "core/shading.h"
#include "core/spaces.h"
#include "core/transforms.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace shadelab;

namespace {
// A small mesh: one triangle with distinct normals, so interpolation matters.
Mesh triangle_mesh() {
    Mesh m;
    m.positions = {{-0.5f, -0.4f, 0.3f}, {0.6f, -0.2f, 0.1f}, {0.0f, 0.7f, 0.5f}};
    m.normals = {glm::normalize(glm::vec3(-0.3f, -0.2f, 1)), glm::normalize(glm::vec3(0.4f, -0.1f, 1)),
                 glm::normalize(glm::vec3(0.0f, 0.5f, 1))};
    m.triangles = {{0, 1, 2}};
    return m;
}

LabState state_in(Space space, glm::vec3 scale, Viewer viewer, Shading shading = Shading::Phong) {
    LabState s;
    s.space = space;
    s.scale = scale;
    s.rotate = {25, -40, 10};
    s.translate = {0.3f, -0.2f, 0.1f};
    s.viewer = viewer;
    s.shading = shading;
    s.camera.eye = {0.5f, 1.0f, 3.5f};
    s.light.position = {1.0f, 1.5f, 3.0f};
    s.exponent = 4.0f;
    return s;
}

SurfaceSample sample(const LabState& s, glm::vec3 barycentric = {0.2f, 0.5f, 0.3f}) {
    return shade_surface(s, make_lighting_frame(s, 4.0f / 3.0f), triangle_mesh(), 0, barycentric);
}
}  // namespace

class SpaceEquivalence : public ::testing::TestWithParam<std::tuple<Viewer, Shading>> {};

TEST_P(SpaceEquivalence, ObjectWorldEyeAgreeUnderASimilarity) {
    const auto [viewer, shading] = GetParam();
    const glm::vec3 uniform{1.7f, 1.7f, 1.7f};
    const SurfaceSample eye = sample(state_in(Space::Eye, uniform, viewer, shading));
    for (Space space : {Space::Object, Space::World}) {
        const SurfaceSample other = sample(state_in(space, uniform, viewer, shading));
        EXPECT_NEAR(other.terms.n_dot_l, eye.terms.n_dot_l, 1e-4f) << space_name(space);
        EXPECT_NEAR(other.terms.r_dot_v, eye.terms.r_dot_v, 1e-4f) << space_name(space);
        EXPECT_NEAR(other.terms.n_dot_h, eye.terms.n_dot_h, 1e-4f) << space_name(space);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(other.color[i], eye.color[i], 1e-4f) << space_name(space);
    }
}

INSTANTIATE_TEST_SUITE_P(AllViewersAndShadings, SpaceEquivalence,
                         ::testing::Combine(::testing::Values(Viewer::Infinite, Viewer::Local),
                                            ::testing::Values(Shading::Flat, Shading::Gouraud, Shading::Phong)));

TEST(Spaces, WorldAndEyeAgreeUnderNonuniformScaleButObjectDoesNot) {
    // V is rigid, so world and eye stay equivalent; M^-1 does not preserve angles, so object space differs.
    const glm::vec3 squash{3.0f, 0.4f, 1.0f};
    const SurfaceSample eye = sample(state_in(Space::Eye, squash, Viewer::Local));
    const SurfaceSample world = sample(state_in(Space::World, squash, Viewer::Local));
    const SurfaceSample object = sample(state_in(Space::Object, squash, Viewer::Local));
    ASSERT_GT(eye.terms.n_dot_l, 0.0f) << "the point must be lit for the comparison to mean something";
    EXPECT_NEAR(world.terms.n_dot_l, eye.terms.n_dot_l, 1e-4f);
    EXPECT_NEAR(world.terms.r_dot_v, eye.terms.r_dot_v, 1e-4f);
    EXPECT_GT(std::abs(object.terms.r_dot_v - eye.terms.r_dot_v), 0.05f);
    EXPECT_GT(glm::length(object.color - eye.color), 0.02f);
    // n.l keeps its sign: (M^-T n).(M d) = n.d, only the lengths differ, so the terminator stays put.
    EXPECT_EQ(object.terms.n_dot_l > 0, eye.terms.n_dot_l > 0);
}

TEST(Spaces, ClipSpaceDistortsTheAngles) {
    const glm::vec3 uniform{1, 1, 1};
    const SurfaceSample eye = sample(state_in(Space::Eye, uniform, Viewer::Infinite));
    const SurfaceSample clip = sample(state_in(Space::Clip, uniform, Viewer::Infinite));
    EXPECT_GT(std::abs(clip.terms.n_dot_l - eye.terms.n_dot_l), 0.01f);
    const LightingFrame f = make_lighting_frame(state_in(Space::Clip, uniform, Viewer::Local), 1.0f);
    EXPECT_FALSE(f.local_viewer);  // the eye is at infinity in clip space
    EXPECT_EQ(f.view_dir, glm::vec3(0, 0, -1));
}

TEST(Spaces, EyeSpaceFormulas) {
    const LabState s = state_in(Space::Eye, {1, 2, 3}, Viewer::Local);
    const LightingFrame f = make_lighting_frame(s, 1.0f);
    EXPECT_EQ(f.eye, glm::vec3(0.0f));
    EXPECT_EQ(f.view_dir, glm::vec3(0, 0, 1));
    const SurfaceSample at = sample(s);
    // v_e = -p_e / |p_e|
    const glm::vec3 expected_v = -glm::normalize(at.position);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(at.v[i], expected_v[i], 1e-5f);
}

TEST(Spaces, LightAttachment) {
    LabState s = state_in(Space::World, {1, 1, 1}, Viewer::Local);
    s.light.position = {0, 0, 0};
    s.light.attach = LightAttach::Camera;
    const glm::vec3 at_camera = light_world_position(s);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(at_camera[i], s.camera.eye[i], 1e-5f);
    s.light.attach = LightAttach::Object;
    const glm::vec3 at_object = light_world_position(s);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(at_object[i], s.translate[i], 1e-5f);
}

TEST(Spaces, SingularModelNeverGivesNaN) {
    for (Space space : {Space::Object, Space::World, Space::Eye, Space::Clip})
        for (NormalTransform nt :
             {NormalTransform::InverseTranspose, NormalTransform::Model, NormalTransform::Cofactor}) {
            LabState s = state_in(space, {1, 0, 1}, Viewer::Local);
            s.normal_transform = nt;
            const LightingFrame f = make_lighting_frame(s, 1.0f);
            const SurfaceSample at = sample(s);
            for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(at.color[i])) << space_name(space);
            EXPECT_TRUE(std::isfinite(at.terms.n_dot_l));
            if (space == Space::Object) {
                EXPECT_EQ(f.space, Space::World);
                EXPECT_FALSE(f.warnings.empty());
            }
            if (nt == NormalTransform::InverseTranspose && space != Space::Object) {
                EXPECT_FALSE(f.warnings.empty()) << space_name(space);
            }
        }
}

TEST(Shading, GouraudInterpolatesClampedVertexColoursFlatUsesTheFaceNormal) {
    const LabState s = state_in(Space::Eye, {1, 1, 1}, Viewer::Local, Shading::Gouraud);
    const LightingFrame f = make_lighting_frame(s, 1.0f);
    const Mesh mesh = triangle_mesh();
    const glm::vec3 b{0.2f, 0.5f, 0.3f};
    glm::vec3 expected(0.0f);
    for (int i = 0; i < 3; ++i) {
        glm::vec3 corner(0.0f);
        corner[i] = 1.0f;
        expected += b[i] * shade_surface(s, f, mesh, 0, corner).color;
    }
    const glm::vec3 got = shade_surface(s, f, mesh, 0, b).color;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1e-6f);

    LabState flat = s;
    flat.shading = Shading::Flat;
    const SurfaceSample a = shade_surface(flat, f, mesh, 0, {1, 0, 0});
    const SurfaceSample c = shade_surface(flat, f, mesh, 0, {0.1f, 0.1f, 0.8f});
    EXPECT_EQ(a.color, c.color);  // one colour for the whole triangle
    const glm::vec3 face = glm::normalize(f.normal_to_space * mesh.face_normal(0));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.n[i], face[i], 1e-6f);
}

// The classic mistake uses the normal as the normal matrix leaves it: under a uniform scale s,
// normals by M come out s times as long (n·l s times too large: with s = 2 the diffuse term
// doubles and the colour clamps), normals by M⁻ᵀ 1/s times; at a vertex the interpolation adds
// nothing, so the vertex's unit normal times s is exactly what is used.
TEST(Shading, WithoutRenormalisingAUniformScaleScalesTheNormal) {
    LabState s = state_in(Space::World, {2, 2, 2}, Viewer::Local);
    s.normal_transform = NormalTransform::Model;
    const glm::vec3 vertex{1, 0, 0};
    const SurfaceSample right = sample(s, vertex);
    s.mistake.no_renormalize = true;
    const SurfaceSample mistaken = sample(s, vertex);
    EXPECT_NEAR(glm::length(right.n), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(mistaken.n), 2.0f, 1e-5f);
    EXPECT_NEAR(mistaken.terms.n_dot_l, 2.0f * right.terms.n_dot_l, 1e-5f);
    EXPECT_NEAR(mistaken.terms.diffuse.x, 2.0f * right.terms.diffuse.x, 1e-5f);

    s.normal_transform = NormalTransform::InverseTranspose;
    EXPECT_NEAR(glm::length(sample(s, vertex).n), 0.5f, 1e-5f);
    s.scale = glm::vec3(1.0f);  // unit normals of a rigid M stay unit at the vertices
    EXPECT_NEAR(glm::length(sample(s, vertex).n), 1.0f, 1e-5f);
}

// w = −z in eye space: the default light lies 1 in front of the default eye plane (w = 1); a light
// behind the eye (w < 0) is mirrored through the eye by the division, one on the plane (w = 0) is
// kept finite at ±1e-6.
TEST(Spaces, TheLightsClipSpaceWSaysWhereItIsForTheProjection) {
    LabState s;
    s.space = Space::Clip;
    const float aspect = 4.0f / 3.0f;
    const glm::vec4 light = projection_matrix(s.camera, aspect) * view_matrix(s.camera) *
                            glm::vec4(s.light.position, 1.0f);
    EXPECT_NEAR(light.w, 1.0f, 1e-6f);
    EXPECT_NEAR(make_lighting_frame(s, aspect).light.x, light.x, 1e-5f);
    s.light.position = {2.0f, 2.5f, 4.0f};  // 1 behind the eye: x/w flips sign
    EXPECT_LT(make_lighting_frame(s, aspect).light.x, 0.0f);
    s.light.position = {2.0f, 2.5f, 3.0f};  // on the eye plane
    const glm::vec3 far = make_lighting_frame(s, aspect).light;
    EXPECT_TRUE(std::isfinite(far.x) && std::abs(far.x) > 1e5f);
}
