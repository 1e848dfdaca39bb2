// Tests of back-face culling's safety conditions (core/culling.h): which meshes are closed and
// wound outwards, and when the eye and the near plane keep clear of the bounding sphere.
#include "core/culling.h"

#include "core/transforms.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

TEST(Culling, TheSphereTheTorusAndTheCubeAreClosedAndWoundOutwards) {
    // Their seams, poles and hard edges have several vertices at one place: one point of the surface.
    for (int tessellation : {3, 4, 16, 64}) {
        EXPECT_TRUE(is_closed_outward(make_sphere(tessellation))) << tessellation;
        EXPECT_TRUE(is_closed_outward(make_torus(tessellation))) << tessellation;
        EXPECT_TRUE(is_closed_outward(make_cube(tessellation))) << tessellation;
    }
}

TEST(Culling, OpenUnweldedOrInsideOutMeshesAreNot) {
    EXPECT_FALSE(is_closed_outward(make_plane(16)));
    EXPECT_FALSE(is_closed_outward(make_teapot(16)));
    EXPECT_FALSE(is_closed_outward(Mesh{}));
    Mesh inside_out = make_sphere(16);
    for (glm::uvec3& t : inside_out.triangles) std::swap(t.y, t.z);
    EXPECT_FALSE(is_closed_outward(inside_out));
    Mesh holed = make_sphere(16);
    holed.triangles.pop_back();
    EXPECT_FALSE(is_closed_outward(holed));
    Mesh doubled = make_sphere(16);  // a triangle twice: its edges have two opposites
    doubled.triangles.push_back(doubled.triangles.front());
    EXPECT_FALSE(is_closed_outward(doubled));
}

TEST(Culling, BackFacesAreHiddenFromTheDefaultCamera) {
    const LabState state;
    EXPECT_TRUE(back_faces_hidden(1.0f, state, state.camera, 16.0f / 9.0f));
}

TEST(Culling, NotWithTheEyeInsideOrTheNearPlaneCuttingTheBoundingSphere) {
    const LabState state;
    Camera camera;
    camera.eye = {0.0f, 0.0f, 0.5f};  // inside
    EXPECT_FALSE(back_faces_hidden(1.0f, state, camera, 1.0f));
    // Outside, but a corner of the near plane (0.1 * sqrt(1 + 2 tan^2 22.5 deg) = 0.116 away) inside.
    camera.eye = {0.0f, 0.0f, 1.1f};
    EXPECT_FALSE(back_faces_hidden(1.0f, state, camera, 1.0f));
    camera.eye = {0.0f, 0.0f, 1.12f};
    EXPECT_TRUE(back_faces_hidden(1.0f, state, camera, 1.0f));
    // A wide view (aspect 4) puts the near corners farther out: 0.1 * sqrt(1 + 17 tan^2 22.5 deg) = 0.198.
    EXPECT_FALSE(back_faces_hidden(1.0f, state, camera, 4.0f));
    EXPECT_FALSE(back_faces_hidden(1.0f, state, camera, 0.25f));
}

TEST(Culling, TheModelMovesAndStretchesTheBoundingSphere) {
    const Camera camera;  // the eye at (0, 0, 3)
    LabState moved;
    moved.translate = {0.0f, 0.0f, 2.5f};
    EXPECT_FALSE(back_faces_hidden(1.0f, moved, camera, 1.0f));
    LabState stretched;  // radius 3 along z: up to the eye
    stretched.scale = {1.0f, 1.0f, 3.0f};
    stretched.rotate = {0.0f, 90.0f, 0.0f};  // turned, the same sphere of radius 3
    EXPECT_FALSE(back_faces_hidden(1.0f, stretched, camera, 1.0f));
    stretched.scale.z = 2.8f;
    EXPECT_TRUE(back_faces_hidden(1.0f, stretched, camera, 1.0f));
    LabState mirrored;
    mirrored.scale = {-1.0f, 1.0f, 1.0f};
    EXPECT_TRUE(back_faces_hidden(1.0f, mirrored, camera, 1.0f));  // the renderer turns the winding
    LabState flattened;
    flattened.scale = {1.0f, 0.0f, 1.0f};
    EXPECT_FALSE(back_faces_hidden(1.0f, flattened, camera, 1.0f));  // singular: no culling
}

}  // namespace
}  // namespace shadelab
