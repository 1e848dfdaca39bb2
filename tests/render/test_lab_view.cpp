// The lab's frame, headless, as the window runs it: a failed OBJ leaves the current mesh and says
// why; a pick made on the screen stays glued to the surface when the model changes; a pick beside
// an off-centre divider is in the same half of the compare view with the lens as without it.
#include "core/compare.h"
#include "core/mesh.h"
#include "core/transforms.h"
#include "platform/headless_lab.h"
#include "ui/keys.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {
std::unique_ptr<HeadlessLab> make_lab() {
    std::string error;
    auto lab = HeadlessLab::create({400, 300}, find_shader_directory(), error);
    EXPECT_TRUE(lab) << error;
    if (lab) lab->view().ui.show_panel = false;  // the 3D view is the whole 400x300
    return lab;
}
}  // namespace

TEST(LabView, AnObjThatFailsKeepsTheCurrentMeshAndShowsTheError) {
    auto lab = make_lab();
    ASSERT_TRUE(lab);
    LabState state;
    lab->frame(state);
    state.mesh = "/no/such/model.obj";
    lab->frame(state);
    EXPECT_EQ(state.mesh, "sphere");
    EXPECT_NE(lab->view().info().mesh_error.find("/no/such/model.obj"), std::string::npos)
        << lab->view().info().mesh_error;
    EXPECT_EQ(lab->view().ui.caption.text, lab->view().info().mesh_error);  // not a dropped file's "Opened"
    state.mesh = "torus";
    lab->frame(state);
    EXPECT_EQ(state.mesh, "torus");
    EXPECT_TRUE(lab->view().info().mesh_error.empty());
}

TEST(LabView, APickOnTheScreenStaysOnTheSurfaceWhenTheModelChanges) {
    auto lab = make_lab();
    ASSERT_TRUE(lab);
    LabState state;
    lab->frame(state);
    ASSERT_TRUE(lab->view().pick_pixel(state, {230.0f, 120.0f}));
    const glm::vec3 kept = state.pick.position;
    EXPECT_NEAR(glm::length(kept), 1.0f, 2e-3f);
    state.scale = {1.5f, 0.7f, 1.0f};
    state.rotate = {0, 35, 10};
    lab->frame(state);
    const Readout& r = lab->view().info().readout;
    ASSERT_TRUE(r.hit);
    EXPECT_EQ(state.pick.position, kept) << "the pick is kept in object coordinates";
    const glm::vec3 expected = model_matrix(state) * glm::vec4(kept, 1.0f);
    EXPECT_LT(glm::distance(r.at.world_position, expected), 1e-4f);
    EXPECT_TRUE(lab->view().info().readout.gpu_pixel.has_value());
}

TEST(LabView, AZeroScaleWarnsAndTheReadoutStaysFinite) {
    auto lab = make_lab();
    ASSERT_TRUE(lab);
    LabState state;
    state.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.85f))};
    state.scale = {1.0f, 1.0f, 0.0f};
    state.show.heatmap = true;
    lab->frame(state);
    const FrameInfo& info = lab->view().info();
    ASSERT_FALSE(info.warnings.empty());
    EXPECT_NE(info.warnings.front().find("singular"), std::string::npos);
    if (info.readout.hit) {
        for (float value : {info.readout.selected_light().terms.n_dot_l, info.readout.selected_light().terms.r_dot_v,
                            info.readout.sample.color.x, info.readout.sample.n.x})
            EXPECT_TRUE(std::isfinite(value));
    }
}

// The frame in which Tab hides or shows the panel is laid out for it already: drawn a frame late,
// the view and the panel overlapped for one frame (and the undo test under Xvfb read that frame).
TEST(LabView, TheFrameOfTabIsLaidOutWithoutOrWithThePanel) {
    auto lab = make_lab();
    ASSERT_TRUE(lab);
    LabState state;
    lab->view().ui.show_panel = true;
    lab->settled_frame(state);
    const int with_panel = lab->view().info().view.size.x;
    ASSERT_LT(with_panel, 400);
    lab->view().ui.keys_pressed.push_back({keys::kTab, false, false});
    lab->frame(state);
    EXPECT_FALSE(lab->view().ui.show_panel);
    EXPECT_EQ(lab->view().info().view.size.x, 400);
    lab->view().ui.keys_pressed.push_back({keys::kTab, false, false});
    lab->frame(state);
    EXPECT_EQ(lab->view().info().view.size.x, with_panel);
}

// The legend names T and B only where they are drawn: on a mesh with texture coordinates, not on
// an OBJ without `vt` lines.
TEST(LabView, TheLegendNamesTAndBOnlyWhereTheTangentFrameIsDrawn) {
    auto lab = make_lab();
    ASSERT_TRUE(lab);
    const auto legend_area = [&](const std::string& mesh, bool tangent_frame) {
        LabState state;
        state.mesh = mesh;
        state.show.tangent_frame = tangent_frame;
        state.rotate = {25, -35, 0};
        state.pick = Pick{true, glm::vec3(0.2f, 0.3f, 1.0f)};  // on the cube's front face, near the sphere
        lab->frame(state);
        for (const PlacedLabel& legend : lab->view().info().layout.legends)
            if (legend.text == "the arrow legend")
                return (legend.rect.max.x - legend.rect.min.x) * (legend.rect.max.y - legend.rect.min.y);
        ADD_FAILURE() << "no arrow legend for " << mesh;
        return 0.0f;
    };
    EXPECT_GT(legend_area("cube", true), legend_area("cube", false)) << "the built-in cube has T and B";
    const std::string obj = std::string(SHADELAB_SOURCE_DIR) + "/tests/data/obj/cube.obj";
    EXPECT_EQ(legend_area(obj, true), legend_area(obj, false)) << "an OBJ without vt has no T and B";
}

// A light beyond the view is named at the view's edge with an arrow the way it lies; one in view
// by its name alone.
TEST(LabView, ALightBeyondTheViewIsNamedWithTheWayToIt) {
    auto lab = make_lab();
    ASSERT_TRUE(lab);
    const auto light_label = [&](glm::vec3 light) {
        LabState state;
        state.lights[0].position = light;
        state.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.3f, 1.0f))};
        lab->frame(state);
        for (const PlacedLabel& label : lab->view().info().layout.labels)  // maybe one with an arrow's: "h, light"
            if (const std::size_t at = label.text.find("light"); at != std::string::npos) return label.text.substr(at);
        return std::string("no light label");
    };
    EXPECT_EQ(light_label({0.5f, 0.4f, 1.2f}), "light");
    EXPECT_EQ(light_label({40.0f, 0.0f, 0.0f}), "light →");
    EXPECT_EQ(light_label({-40.0f, 0.0f, 0.0f}), "light ←");
    EXPECT_EQ(light_label({0.0f, 40.0f, 0.0f}), "light ↑");
    EXPECT_EQ(light_label({30.0f, -30.0f, 0.0f}), "light ↘");
}

// The lens widens the view about its centre, so it moves a point beside an off-centre band edge
// towards the middle. The edge moves with it: the frame reads the pick out, and draws its pixel, in
// the band that band_at (check-lesson's rule, which knows no lens) names. state's object is too big
// for its camera's own view, so the frame widens it; the pick is 3 pixels left of edge (a fraction
// of the camera's picture), in band, and other is a band that differs from it there.
static void expect_pick_beside_edge_stays_in_its_band(LabState state, float edge, int band, int other) {
    auto lab = make_lab();
    ASSERT_TRUE(lab);
    const glm::ivec2 size{400, 300};
    const Mesh mesh = make_builtin_mesh(state.mesh, state.tessellation);
    const glm::vec2 beside_edge{edge * float(size.x) - 3.0f, 150.0f};  // in the camera's own view
    const auto hit = pick(mesh, model_matrix(state), pixel_ray(state.camera, size, beside_edge));
    ASSERT_TRUE(hit);
    state.pick = Pick{true, hit->object_position};
    ASSERT_EQ(band_at(state, state.pick.position, size), band);
    lab->frame(state);
    const FrameInfo& info = lab->view().info();
    ASSERT_LT(lab->view().ui.framing.lens, 0.9f) << "the view is not widened: the test tests nothing";
    EXPECT_EQ(info.pick_band, band);
    ASSERT_TRUE(info.readout.gpu_pixel.has_value());
    const glm::vec3 drawn = *info.readout.gpu_pixel;
    EXPECT_LT(glm::distance(drawn, info.readout.sample.color), 0.02f) << "the pixel under the pick is not its band's";
    EXPECT_GT(glm::distance(drawn, info.band_readouts[std::size_t(other)].sample.color), 0.1f)
        << "the bands do not differ there";
}

TEST(LabView, APickBesideAnOffCentreDividerStaysInItsHalfWithALens) {
    LabState state;
    state.scale = glm::vec3(1.6f);
    state.compare.what = Compare::Ka;  // the ambient term: the halves differ in the shade too
    state.compare.left.ka = 0.8f;
    state.compare.divider = 0.3f;
    expect_pick_beside_edge_stays_in_its_band(state, state.compare.divider, 0, 1);
}

// The same for the shading in three bands, beside the first third: flat shading against Phong's.
TEST(LabView, APickBesideAThirdStaysInItsBandWithALens) {
    LabState state;
    state.scale = glm::vec3(1.6f);
    state.tessellation = 8;  // coarse facets
    state.compare.what = Compare::Shading;
    state.compare.three = true;
    state.lights[0].position = {-1.0f, 0.0f, 4.0f};  // Phong's highlight near the first third, not flat's
    expect_pick_beside_edge_stays_in_its_band(state, 1.0f / 3.0f, 0, 2);
}
