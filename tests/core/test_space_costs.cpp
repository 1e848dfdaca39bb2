#include "core/space_costs.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {
SpaceCost cost(Space space, LightAttach light, Viewer viewer) {
    LabState s;
    s.space = space;
    s.lights[0].attach = light;
    s.viewer = viewer;
    return space_cost(s);
}
}  // namespace

TEST(SpaceCosts, ObjectSpaceIsCheapestPerVertex) {
    for (Viewer v : {Viewer::Infinite, Viewer::Local}) {
        const int object = cost(Space::Object, LightAttach::World, v).vertex_total();
        EXPECT_EQ(object, 1);
        EXPECT_EQ(cost(Space::World, LightAttach::World, v).vertex_total(), 3);
        EXPECT_EQ(cost(Space::Eye, LightAttach::World, v).vertex_total(), 3);
    }
}

TEST(SpaceCosts, TheLightIsFreeInItsOwnSpace) {
    EXPECT_EQ(cost(Space::Object, LightAttach::Object, Viewer::Infinite).per_frame[0].multiplications, 0);
    EXPECT_EQ(cost(Space::World, LightAttach::World, Viewer::Infinite).per_frame[0].multiplications, 0);
    EXPECT_EQ(cost(Space::Eye, LightAttach::Camera, Viewer::Infinite).per_frame[0].multiplications, 0);
    EXPECT_EQ(cost(Space::Eye, LightAttach::World, Viewer::Infinite).per_frame[0].multiplications, 1);
    EXPECT_EQ(cost(Space::Eye, LightAttach::World, Viewer::Infinite).per_frame[0].what, "L_e = V L_w or VM L_m");
}

TEST(SpaceCosts, EyeSpaceGetsTheViewerForFree) {
    EXPECT_EQ(cost(Space::Eye, LightAttach::Camera, Viewer::Local).frame_total(), 0);
    EXPECT_EQ(cost(Space::World, LightAttach::World, Viewer::Local).frame_total(), 1);
    EXPECT_EQ(cost(Space::Object, LightAttach::World, Viewer::Local).frame_total(), 2);
}

TEST(SpaceCosts, EachLightIsCountedOnItsOwnAndOnlyTheLightsThatShine) {
    LabState s;
    s.space = Space::Eye;
    s.viewer = Viewer::Local;
    s.lights[0].attach = LightAttach::Camera;   // free in eye space
    s.lights[1].attach = LightAttach::World;    // L2_e = V L2_w
    s.lights[2].attach = LightAttach::Object;   // L3_e = VM L3_m
    s.lights[2].type = LightType::Directional;  // the same one product: w = 0 only drops the translation
    s.lights[3].attach = LightAttach::World;    // does not shine
    s.light_count = 3;
    const SpaceCost c = space_cost(s);
    ASSERT_EQ(c.per_frame.size(), 4u);  // three lights, then the eye
    EXPECT_EQ(c.per_frame[0].what, "L1 given in this space");
    EXPECT_EQ(c.per_frame[1].what, "L2_e = V L2_w or VM L2_m");
    EXPECT_EQ(c.per_frame[2].multiplications, 1);
    EXPECT_EQ(c.frame_total(), 2);
    EXPECT_EQ(c.vertex_total(), 3) << "a light costs nothing per vertex: l is computed, not transformed";
    s.light_count = 4;
    EXPECT_EQ(space_cost(s).frame_total(), 3);
}

// Tangent space pays eye space's three products, T_e = VM T_m, and per vertex one product for each
// light's l and one for v (app/README.md derives it: 5 + k with k lights); per frame it is eye space.
TEST(SpaceCosts, TangentSpaceMovesEachLightAndTheViewPerVertex) {
    LabState s;
    s.space = Space::Tangent;
    s.viewer = Viewer::Local;
    for (int lights = 1; lights <= kMaxLights; ++lights) {
        s.light_count = lights;
        const SpaceCost c = space_cost(s);
        EXPECT_EQ(c.vertex_total(), 5 + lights);
        EXPECT_EQ(c.per_vertex.size(), std::size_t(4 + lights + 1));
        LabState eye = s;
        eye.space = Space::Eye;
        EXPECT_EQ(c.frame_total(), space_cost(eye).frame_total());
    }
    s.light_count = 1;
    EXPECT_EQ(space_cost(s).per_vertex[4].what, "l_t = [T B n]^T l_e");
    s.light_count = 2;
    EXPECT_EQ(space_cost(s).per_vertex[5].what, "l2_t = [T B n]^T l2_e");
    EXPECT_EQ(space_cost(s).per_vertex.back().what, "v_t = [T B n]^T v_e");
}
