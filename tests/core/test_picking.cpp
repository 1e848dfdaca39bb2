#include "core/picking.h"

#include "core/transforms.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(Picking, CentreRayHitsTheFrontOfTheSphere) {
    const LabState s;
    const Mesh sphere = make_sphere(64);
    const Readout r = make_readout(s, sphere, {801, 601}, glm::ivec2{400, 300});
    ASSERT_TRUE(r.hit);
    EXPECT_NEAR(r.at.world_position.z, 1.0f, 2e-3f);
    EXPECT_NEAR(r.at.world_position.x, 0.0f, 1e-2f);
    EXPECT_NEAR(r.at.distance, 2.0f, 2e-3f);
    EXPECT_NEAR(r.at.barycentric.x + r.at.barycentric.y + r.at.barycentric.z, 1.0f, 1e-5f);
    EXPECT_FALSE(r.faces_away_from_viewer);
}

TEST(Picking, CornerPixelMisses) {
    const Readout r = make_readout(LabState{}, make_sphere(16), {800, 600}, glm::ivec2{0, 0});
    EXPECT_FALSE(r.hit);
}

TEST(Picking, RowsCountFromTheTop) {
    const LabState s;
    const Ray up = pixel_ray(s.camera, {800, 600}, {400, 100});
    EXPECT_GT(up.direction.y, 0.0f);
}

TEST(Picking, HitPointLiesOnTheTransformedSurface) {
    LabState s;
    s.scale = {1.5f, 0.5f, 1.0f};
    s.rotate = {0, 30, 20};
    const Mesh sphere = make_sphere(128);
    const glm::mat4 model = model_matrix(s);
    for (glm::ivec2 pixel : {glm::ivec2{400, 300}, glm::ivec2{500, 280}, glm::ivec2{330, 320}}) {
        const Readout r = make_readout(s, sphere, {800, 600}, pixel);
        ASSERT_TRUE(r.hit) << pixel.x;
        EXPECT_NEAR(glm::length(r.at.object_position), 1.0f, 1e-3f);  // on the unit sphere, in object space
        const glm::vec3 world = model * glm::vec4(r.at.object_position, 1.0f);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(world[i], r.at.world_position[i], 1e-4f);
        // and on the ray through the pixel
        const Ray ray = pixel_ray(s.camera, {800, 600}, glm::vec2(pixel));
        const glm::vec3 along = ray.origin + r.at.distance * ray.direction;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(along[i], world[i], 1e-4f);
    }
}

TEST(Picking, ReadoutSaysWhenThePointFacesAwayFromTheLight) {
    LabState s;
    s.lights[0].position = {0, 0, -5};  // behind the sphere
    const Readout r = make_readout(s, make_sphere(32), {800, 600}, glm::ivec2{400, 300});
    ASSERT_TRUE(r.hit);
    EXPECT_TRUE(r.faces_away_from_light);
    EXPECT_EQ(r.selected_light().terms.specular, glm::vec3(0.0f));
}

TEST(Picking, TheReadoutShowsTheSelectedLightAndTheColourOfAll) {
    LabState s;
    s.lights[0].position = {0, 0, -5};  // behind the sphere
    s.light_count = 2;                  // light 2 at (-3, 1, 2) lights the front
    const Mesh sphere = make_sphere(32);
    Readout r = make_readout(s, sphere, {800, 600}, glm::ivec2{400, 300});
    ASSERT_TRUE(r.hit);
    ASSERT_EQ(r.sample.lights.size(), 2u);
    EXPECT_EQ(r.light, 0);
    EXPECT_TRUE(r.faces_away_from_light);
    s.selected_light = 2;
    r = make_readout(s, sphere, {800, 600}, glm::ivec2{400, 300});
    EXPECT_EQ(r.light, 1);
    EXPECT_FALSE(r.faces_away_from_light);
    EXPECT_GT(r.selected_light().terms.n_dot_l, 0.0f);
    const glm::vec3 both = r.sample.lights[0].terms.sum() + r.sample.lights[1].terms.sum();
    EXPECT_EQ(r.sample.lit_color, glm::clamp(both, 0.0f, 1.0f));
}

TEST(Picking, ClosestSurfacePointFindsThePickAgainAfterRetessellation) {
    const LabState s;
    const Readout r = make_readout(s, make_sphere(32), {800, 600}, glm::ivec2{450, 260});
    ASSERT_TRUE(r.hit);
    const auto again = closest_surface_point(make_sphere(32), r.at.object_position);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->triangle, r.at.triangle);
    EXPECT_LT(glm::distance(again->object_position, r.at.object_position), 1e-5f);
    const auto finer = closest_surface_point(make_sphere(128), r.at.object_position);
    ASSERT_TRUE(finer);
    EXPECT_LT(glm::distance(finer->object_position, r.at.object_position), 0.01f);
    // Off the surface: the nearest point is on it, in the same direction.
    const auto outside = closest_surface_point(make_sphere(64), {0.0f, 0.0f, 2.0f});
    ASSERT_TRUE(outside);
    EXPECT_NEAR(outside->object_position.z, 1.0f, 1e-3f);
}

TEST(Picking, ThePickStaysGluedToTheSurfaceWhenTheModelChanges) {
    // Picked once, kept in object coordinates: after scaling and rotating, the same surface point
    // is found again and sits where M puts it, on the transformed surface, under its own pixel.
    LabState s;
    const Mesh sphere = make_sphere(64);
    const Readout first = make_readout(s, sphere, {800, 600}, glm::ivec2{460, 250});
    ASSERT_TRUE(first.hit);
    const glm::vec3 kept = first.at.object_position;
    s.scale = {1.8f, 0.6f, 1.2f};
    s.rotate = {15, 40, -10};
    s.translate = {0.2f, -0.1f, 0.0f};
    const auto again = closest_surface_point(sphere, kept);
    ASSERT_TRUE(again);
    EXPECT_LT(glm::distance(again->object_position, kept), 1e-5f);
    const Readout moved = make_readout(s, sphere, {800, 600}, *again);
    const glm::vec3 expected_world = model_matrix(s) * glm::vec4(kept, 1.0f);
    EXPECT_LT(glm::distance(moved.at.world_position, expected_world), 1e-5f);
    // Casting a ray at the moved point from the eye hits that very point (it is on the surface).
    const Ray ray{s.camera.eye, glm::normalize(expected_world - s.camera.eye)};
    const auto hit = pick(sphere, model_matrix(s), ray);
    ASSERT_TRUE(hit);
    EXPECT_LT(glm::distance(hit->world_position, expected_world), 1e-3f);
}
