#include "core/space_costs.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(SpaceCosts, ObjectSpaceIsCheapestPerVertex) {
    for (Viewer v : {Viewer::Infinite, Viewer::Local}) {
        const int object = space_cost(Space::Object, LightAttach::World, v).vertex_total();
        EXPECT_EQ(object, 1);
        EXPECT_EQ(space_cost(Space::World, LightAttach::World, v).vertex_total(), 3);
        EXPECT_EQ(space_cost(Space::Eye, LightAttach::World, v).vertex_total(), 3);
    }
}

TEST(SpaceCosts, TheLightIsFreeInItsOwnSpace) {
    EXPECT_EQ(space_cost(Space::Object, LightAttach::Object, Viewer::Infinite).per_frame[0].multiplications, 0);
    EXPECT_EQ(space_cost(Space::World, LightAttach::World, Viewer::Infinite).per_frame[0].multiplications, 0);
    EXPECT_EQ(space_cost(Space::Eye, LightAttach::Camera, Viewer::Infinite).per_frame[0].multiplications, 0);
    EXPECT_EQ(space_cost(Space::Eye, LightAttach::World, Viewer::Infinite).per_frame[0].multiplications, 1);
}

TEST(SpaceCosts, EyeSpaceGetsTheViewerForFree) {
    EXPECT_EQ(space_cost(Space::Eye, LightAttach::Camera, Viewer::Local).frame_total(), 0);
    EXPECT_EQ(space_cost(Space::World, LightAttach::World, Viewer::Local).frame_total(), 1);
    EXPECT_EQ(space_cost(Space::Object, LightAttach::World, Viewer::Local).frame_total(), 2);
}
