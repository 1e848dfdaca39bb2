// What the gizmos draw at a pick: n, v and the selected light's l, r, h, and a marker for every
// light that shines (a point light where it is, a directional one as a sun out along its
// direction, with an arrow the way its light travels); on request the tangent frame T, B, N.
#include "core/transforms.h"
#include "platform/headless_lab.h"
#include "ui/gizmos.h"
#include "ui/theme.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-4f) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << "component " << i;
}

struct Built {
    Gizmos gizmos;
    Readout world_readout;
};

Built gizmos_for(const LabState& state) {
    std::string error;
    auto lab = HeadlessLab::create({400, 300}, find_shader_directory(), error);
    EXPECT_TRUE(lab) << error;
    if (!lab) return {};
    LabState s = state;
    lab->frame(s);
    const Mesh mesh = make_builtin_mesh(s.mesh, s.tessellation);
    return {build_gizmos(s, lab->view().info(), mesh), lab->view().info().world_readout};
}

// The label drawn beside the marker at position, or "" if none.
std::string marker_label(const Gizmos& g, glm::vec3 position) {
    for (const Label& label : g.labels)
        if (label.from == label.world && glm::distance(label.world, position) < 1e-4f) return label.text;
    return "";
}

LabState three_lights() {
    LabState s;
    s.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.85f))};
    s.translate = {0.2f, 0.0f, 0.0f};
    s.light_count = 3;
    s.lights[1] = Light{LightType::Directional, {-1.0f, 0.5f, 1.0f}, LightAttach::World, {0.2f, 0.4f, 1.0f}};
    s.lights[2] = Light{LightType::Point, {0.0f, -2.0f, 1.0f}, LightAttach::World, {1.0f, 0.5f, 0.0f}};
    return s;
}

}  // namespace

TEST(Gizmos, OneLightIsMarkedWhereItIsAndLabelledLight) {
    LabState s;
    s.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.85f))};
    const Built b = gizmos_for(s);
    ASSERT_EQ(b.gizmos.markers.size(), 1u);
    expect_near(b.gizmos.markers[0].position, s.lights[0].position);
    EXPECT_EQ(marker_label(b.gizmos, s.lights[0].position), "light");
    EXPECT_EQ(b.gizmos.arrows.size(), 5u);  // n, l, v, r, h
}

TEST(Gizmos, EveryLightIsMarkedAndADirectionalOneIsASunWithAnArrow) {
    const LabState s = three_lights();
    const Built b = gizmos_for(s);
    ASSERT_EQ(b.gizmos.markers.size(), 3u);
    const glm::vec3 towards = glm::normalize(s.lights[1].position);
    const glm::vec3 sun = s.translate + kSunDistance * towards;  // out from the model's origin
    EXPECT_EQ(marker_label(b.gizmos, s.lights[0].position), "light 1");
    EXPECT_EQ(marker_label(b.gizmos, sun), "light 2, directional");
    EXPECT_EQ(marker_label(b.gizmos, s.lights[2].position), "light 3");
    expect_near(b.gizmos.markers[1].position, sun);
    expect_near(b.gizmos.markers[2].position, s.lights[2].position);
    EXPECT_EQ(b.gizmos.markers[1].color, s.lights[1].color);
    ASSERT_EQ(b.gizmos.arrows.size(), 6u);  // n, l, v, r, h, then the sun's arrow
    expect_near(b.gizmos.arrows.back().origin, sun);
    expect_near(glm::normalize(b.gizmos.arrows.back().direction), -towards);
}

TEST(Gizmos, LRAndHAreTheSelectedLights) {
    LabState s = three_lights();
    for (int selected : {1, 2, 3}) {
        s.selected_light = selected;
        const Built b = gizmos_for(s);
        ASSERT_TRUE(b.world_readout.hit);
        const LightSample& light = b.world_readout.sample.lights.at(std::size_t(selected - 1));
        const std::size_t l = 1;  // n, l, v, r, h come first
        expect_near(glm::normalize(b.gizmos.arrows[l].direction), light.l);
        expect_near(glm::normalize(b.gizmos.arrows[l + 2].direction), glm::normalize(light.terms.r));
        expect_near(glm::normalize(b.gizmos.arrows[l + 3].direction), glm::normalize(light.terms.h));
    }
}

TEST(Gizmos, NoMarkersWithoutTheArrowsOrAPick) {
    LabState s = three_lights();
    s.show.gizmos = false;
    EXPECT_TRUE(gizmos_for(s).gizmos.markers.empty());
    s.show.gizmos = true;
    s.pick.active = false;
    EXPECT_TRUE(gizmos_for(s).gizmos.markers.empty());
}

TEST(Gizmos, TheTangentFrameAtThePickIsTheSpheresTurnedByTheModel) {
    LabState s;
    s.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.85f))};
    s.rotate = {0.0f, 30.0f, 0.0f};
    s.show.tangent_frame = true;
    const Built b = gizmos_for(s);
    ASSERT_EQ(b.gizmos.arrows.size(), 8u);  // n, l, v, r, h, then T, B, N
    // On the sphere T = (cos phi, 0, -sin phi) = (z, 0, -x)/|(z, 0, -x)| at p, N = p, B = N x T.
    const glm::vec3 p = b.world_readout.at.object_position;
    const glm::mat3 turn(model_matrix(s));
    const glm::vec3 t = turn * glm::normalize(glm::vec3(p.z, 0.0f, -p.x)), n = turn * glm::normalize(p);
    expect_near(glm::normalize(b.gizmos.arrows[5].direction), t, 2e-2f);  // interpolated across a triangle
    expect_near(glm::normalize(b.gizmos.arrows[6].direction), glm::cross(n, t), 2e-2f);
    expect_near(glm::normalize(b.gizmos.arrows[7].direction), n, 2e-2f);
    EXPECT_EQ(b.gizmos.labels[5].text, "T");
    EXPECT_EQ(b.gizmos.labels[6].text, "B");
    EXPECT_EQ(b.gizmos.labels[7].text, "N");
    EXPECT_EQ(b.gizmos.arrows[5].color, theme_palette(Theme::Dark).view.vectors[6]);  // the default theme's
    EXPECT_EQ(b.gizmos.arrows[6].color, theme_palette(Theme::Dark).view.vectors[7]);
}

TEST(Gizmos, UnderANonuniformScaleTStaysAlongTheSurfaceAndBNAcrossIt) {
    // The plane's T is x and B is y; scaled and turned about z, T follows the surface (by M), N
    // its normal (by M^-T), and B = N x T.
    LabState s;
    s.mesh = "plane";
    s.pick = Pick{true, glm::vec3(0.2f, 0.1f, 0.0f)};
    s.scale = {3.0f, 0.5f, 1.0f};
    s.rotate = {0.0f, 0.0f, 30.0f};
    const Mesh mesh = make_plane(16);
    const auto hit = closest_surface_point(mesh, s.pick.position);
    ASSERT_TRUE(hit);
    const auto frame = world_tangent_frame(s, mesh, *hit);
    ASSERT_TRUE(frame);
    const float a = glm::radians(30.0f);
    expect_near(frame->t, {std::cos(a), std::sin(a), 0.0f});
    expect_near(frame->b, {-std::sin(a), std::cos(a), 0.0f});
    expect_near(frame->n, {0.0f, 0.0f, 1.0f});
}

TEST(Gizmos, AMeshWithoutTextureCoordinatesHasNoTangentFrame) {
    Mesh mesh = make_sphere(8);
    mesh.texcoords.clear();
    mesh.tangents.clear();
    const auto hit = closest_surface_point(mesh, glm::vec3(0.0f, 0.0f, 1.0f));
    ASSERT_TRUE(hit);
    EXPECT_FALSE(world_tangent_frame(LabState{}, mesh, *hit));
}
