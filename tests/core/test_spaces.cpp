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
    s.lights[0].position = {1.0f, 1.5f, 3.0f};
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
        EXPECT_NEAR(other.lights[0].terms.n_dot_l, eye.lights[0].terms.n_dot_l, 1e-4f) << space_name(space);
        EXPECT_NEAR(other.lights[0].terms.r_dot_v, eye.lights[0].terms.r_dot_v, 1e-4f) << space_name(space);
        EXPECT_NEAR(other.lights[0].terms.n_dot_h, eye.lights[0].terms.n_dot_h, 1e-4f) << space_name(space);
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
    ASSERT_GT(eye.lights[0].terms.n_dot_l, 0.0f) << "the point must be lit for the comparison to mean something";
    EXPECT_NEAR(world.lights[0].terms.n_dot_l, eye.lights[0].terms.n_dot_l, 1e-4f);
    EXPECT_NEAR(world.lights[0].terms.r_dot_v, eye.lights[0].terms.r_dot_v, 1e-4f);
    EXPECT_GT(std::abs(object.lights[0].terms.r_dot_v - eye.lights[0].terms.r_dot_v), 0.05f);
    EXPECT_GT(glm::length(object.color - eye.color), 0.02f);
    // n.l keeps its sign: (M^-T n).(M d) = n.d, only the lengths differ, so the terminator stays put.
    EXPECT_EQ(object.lights[0].terms.n_dot_l > 0, eye.lights[0].terms.n_dot_l > 0);
}

TEST(Spaces, ClipSpaceDistortsTheAngles) {
    const glm::vec3 uniform{1, 1, 1};
    const SurfaceSample eye = sample(state_in(Space::Eye, uniform, Viewer::Infinite));
    const SurfaceSample clip = sample(state_in(Space::Clip, uniform, Viewer::Infinite));
    EXPECT_GT(std::abs(clip.lights[0].terms.n_dot_l - eye.lights[0].terms.n_dot_l), 0.01f);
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
    s.lights[0].position = {0, 0, 0};
    s.lights[0].attach = LightAttach::Camera;
    const glm::vec4 at_camera = light_in_world(s, 0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(at_camera[i], s.camera.eye[i], 1e-5f);
    EXPECT_EQ(at_camera.w, 1.0f);
    s.lights[0].attach = LightAttach::Object;
    const glm::vec4 at_object = light_in_world(s, 0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(at_object[i], s.translate[i], 1e-5f);
}

TEST(Spaces, ADirectionalLightTurnsWithItsFrameButIsNotMoved) {
    LabState s = state_in(Space::World, {1, 1, 1}, Viewer::Local);
    s.rotate = {0, 90, 0};  // R_y(90): +z goes to +x
    s.translate = {5, 6, 7};
    s.lights[0] = Light{LightType::Directional, {0, 0, 2}, LightAttach::Object, {1, 1, 1}};
    const glm::vec4 d = light_in_world(s, 0);
    EXPECT_EQ(d.w, 0.0f);
    EXPECT_NEAR(d.x, 2.0f, 1e-5f);  // turned by R, not moved by T
    EXPECT_NEAR(d.y, 0.0f, 1e-5f);
    EXPECT_NEAR(d.z, 0.0f, 1e-5f);
}

TEST(Spaces, ADirectionalLightGivesTheSameLAtEveryPoint) {
    for (Space space : {Space::Object, Space::World, Space::Eye}) {
        LabState s = state_in(space, {1, 1, 1}, Viewer::Local);
        s.lights[0].type = LightType::Directional;
        const LightingFrame f = make_lighting_frame(s, 1.0f);
        ASSERT_EQ(f.lights.size(), 1u);
        EXPECT_EQ(f.lights[0].position.w, 0.0f) << space_name(space);
        const glm::vec3 here = sample(s, {0.8f, 0.1f, 0.1f}).lights[0].l,
                        there = sample(s, {0.1f, 0.1f, 0.8f}).lights[0].l;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(here[i], there[i], 1e-6f) << space_name(space);
        const glm::vec3 point_l = sample(state_in(space, {1, 1, 1}, Viewer::Local), {0.8f, 0.1f, 0.1f}).lights[0].l;
        EXPECT_GT(glm::length(here - point_l), 0.01f) << "the point light at the same place would differ";
    }
}

TEST(Spaces, BlinnPhongsHalfwayIsOneVectorForDirectionalLightsAndTheInfiniteViewer) {
    LabState s = state_in(Space::World, {1, 1, 1}, Viewer::Infinite);
    s.lighting = Lighting::BlinnPhong;
    s.lights[0].type = LightType::Directional;
    const glm::vec3 h1 = sample(s, {0.8f, 0.1f, 0.1f}).lights[0].terms.h,
                    h2 = sample(s, {0.1f, 0.1f, 0.8f}).lights[0].terms.h;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(h1[i], h2[i], 1e-6f);
    s.viewer = Viewer::Local;  // v changes from point to point, and h with it
    EXPECT_GT(
        glm::length(sample(s, {0.8f, 0.1f, 0.1f}).lights[0].terms.h - sample(s, {0.1f, 0.1f, 0.8f}).lights[0].terms.h),
        1e-3f);
}

TEST(Spaces, InClipSpaceADirectionalLightIsItsVanishingPoint) {
    LabState s = state_in(Space::Clip, {1, 1, 1}, Viewer::Local);
    s.lights[0] = Light{LightType::Directional, {1, 2, -3}, LightAttach::World, {1, 1, 1}};
    const LightingFrame f = make_lighting_frame(s, 1.0f);
    ASSERT_EQ(f.lights.size(), 1u);
    EXPECT_EQ(f.lights[0].position.w, 1.0f) << "after the division by w it is a point";
    // The vanishing point is where a point far along the direction projects to.
    const glm::mat4 pv = projection_matrix(s.camera, 1.0f) * view_matrix(s.camera);
    const glm::vec4 far = pv * glm::vec4(1e4f * glm::vec3(1, 2, -3), 1.0f);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(f.lights[0].position[i], far[i] / far.w, 1e-3f);
}

TEST(Spaces, SeveralLightsAddUpAndEachKeepsItsColour) {
    LabState one = state_in(Space::Eye, {1, 1, 1}, Viewer::Local);
    one.material.ks = 0.0f;  // keep the sum below 1, so that no clamping hides it
    one.material.kd = 0.3f;
    LabState two = one;
    two.light_count = 2;
    two.lights[1] = Light{LightType::Directional, {-1, 0.5f, 2}, LightAttach::Camera, {0.2f, 0.4f, 0.6f}};
    const SurfaceSample a = sample(one), b = sample(two);
    ASSERT_EQ(b.lights.size(), 2u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(b.lights[0].terms.diffuse[i], a.lights[0].terms.diffuse[i], 1e-6f);
        EXPECT_NEAR(b.color[i], a.color[i] + b.lights[1].terms.sum()[i], 1e-6f);
    }
    EXPECT_LT(b.color.x, 1.0f);
    // Ambient is per light: ka C Li for each.
    EXPECT_NEAR(b.lights[1].terms.ambient.z, two.material.ka * two.material.color.z * 0.6f, 1e-6f);
}

TEST(Spaces, SeveralLightsAgreeAcrossObjectWorldAndEyeUnderASimilarity) {
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        const auto lit = [&](Space space) {
            LabState s = state_in(space, {1.3f, 1.3f, 1.3f}, Viewer::Local, shading);
            s.light_count = 3;
            s.lights[1] = Light{LightType::Directional, {-1, 0.5f, 2}, LightAttach::Camera, {0.2f, 0.4f, 0.6f}};
            s.lights[2] = Light{LightType::Point, {0.5f, -1, 1}, LightAttach::Object, {0.5f, 0.3f, 0.1f}};
            return sample(s);
        };
        const SurfaceSample eye = lit(Space::Eye);
        for (Space space : {Space::Object, Space::World}) {
            const SurfaceSample other = lit(space);
            for (std::size_t i = 0; i < 3; ++i)
                EXPECT_NEAR(other.lights[i].terms.n_dot_l, eye.lights[i].terms.n_dot_l, 1e-4f) << space_name(space);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(other.color[c], eye.color[c], 1e-4f) << space_name(space);
        }
    }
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
            EXPECT_TRUE(std::isfinite(at.lights[0].terms.n_dot_l));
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
    EXPECT_NEAR(mistaken.lights.at(0).terms.n_dot_l, 2.0f * right.lights.at(0).terms.n_dot_l, 1e-5f);
    EXPECT_NEAR(mistaken.lights.at(0).terms.diffuse.x, 2.0f * right.lights.at(0).terms.diffuse.x, 1e-5f);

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
                            glm::vec4(s.lights[0].position, 1.0f);
    EXPECT_NEAR(light.w, 1.0f, 1e-6f);
    const auto first_light = [&] { return glm::vec3(make_lighting_frame(s, aspect).lights.at(0).position); };
    EXPECT_NEAR(first_light().x, light.x, 1e-5f);
    s.lights[0].position = {2.0f, 2.5f, 4.0f};  // 1 behind the eye: x/w flips sign
    EXPECT_LT(first_light().x, 0.0f);
    s.lights[0].position = {2.0f, 2.5f, 3.0f};  // on the eye plane
    const glm::vec3 far = first_light();
    EXPECT_TRUE(std::isfinite(far.x) && std::abs(far.x) > 1e5f);
}
