// Normal maps: the built-in maps are unit tangent-space normals that tilt; sampling is bilinear
// and repeats; a PNG reads back as its normals (bottom row at v = 0) and a file that is not a normal
// map is refused saying why; a mesh without texture coordinates is refused only when a map or
// tangent space asks for them. With the map, object, world, eye and tangent space light a sphere
// alike, clip space does not, and the mistake of skipping T, B, N changes the picture.
#include "core/normal_map.h"
#include "core/obj_loader.h"
#include "core/picking.h"
#include "core/png_io.h"
#include "core/shading.h"
#include "core/spaces.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace shadelab;

namespace {

NormalMap two_by_two() { return NormalMap{2, 2, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}; }

// The largest colour difference over a grid of points on every 7th triangle of the mesh.
float largest_difference(const LabState& a, const LabState& b, const Mesh& mesh) {
    const LightingFrame fa = make_lighting_frame(a, 1.0f), fb = make_lighting_frame(b, 1.0f);
    float largest = 0.0f;
    for (std::size_t t = 0; t < mesh.triangles.size(); t += 7) {
        const glm::vec3 bary(0.2f, 0.5f, 0.3f);
        const glm::vec3 d = glm::abs(shade_surface(a, fa, mesh, t, bary).color -
                                     shade_surface(b, fb, mesh, t, bary).color);
        largest = std::max({largest, d.x, d.y, d.z});
    }
    return largest;
}

LabState bumpy_sphere(Space space) {
    LabState s;
    s.space = space;
    s.normal_map.source = "bumps";
    s.rotate = {20, 35, 0};
    s.scale = {1.3f, 1.3f, 1.3f};
    s.tessellation = 48;
    return s;
}

}  // namespace

TEST(NormalMap, BuiltinMapsAreUnitOutwardAndTilted) {
    for (const char* name : {"bumps", "bricks", "waves"}) {
        SCOPED_TRACE(name);
        const NormalMap map = make_builtin_normal_map(name);
        ASSERT_EQ(map.texels.size(), std::size_t(map.width) * std::size_t(map.height));
        float most_tilted = 1.0f;
        for (const glm::vec3& n : map.texels) {
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
            EXPECT_GT(n.z, 0.0f);
            most_tilted = std::min(most_tilted, n.z);
        }
        EXPECT_LT(most_tilted, 0.8f) << "the map hardly tilts the normal anywhere";
    }
}

TEST(NormalMap, SamplingIsBilinearAndRepeats) {
    const NormalMap map = two_by_two();
    // Texel centres give the texels themselves; half way between them the average.
    EXPECT_EQ(sample_normal_map(map, {0.25f, 0.25f}), glm::vec3(0, 0, 1));
    EXPECT_EQ(sample_normal_map(map, {0.75f, 0.25f}), glm::vec3(1, 0, 0));
    EXPECT_EQ(sample_normal_map(map, {0.25f, 0.75f}), glm::vec3(0, 1, 0));
    const glm::vec3 middle = sample_normal_map(map, {0.5f, 0.25f});
    EXPECT_NEAR(middle.x, 0.5f, 1e-6f);
    EXPECT_NEAR(middle.z, 0.5f, 1e-6f);
    // At u = 0 the left edge blends with the right-hand texel (repeat), and u + 1 gives the same.
    const glm::vec3 edge = sample_normal_map(map, {0.0f, 0.25f});
    EXPECT_NEAR(edge.x, 0.5f, 1e-6f);
    EXPECT_LT(glm::length(sample_normal_map(map, {1.3f, -0.6f}) - sample_normal_map(map, {0.3f, 0.4f})), 1e-6f);
}

TEST(NormalMap, StrengthScalesTheTiltAndTilingRepeats) {
    const NormalMap map = make_builtin_normal_map("bumps");
    NormalMapSettings flat{"bumps", 0.0f, 1.0f};
    EXPECT_EQ(mapped_normal(map, flat, {0.3f, 0.21f}), glm::vec3(0, 0, 1));
    const NormalMapSettings once{"bumps", 1.0f, 1.0f}, twice{"bumps", 1.0f, 2.0f};
    EXPECT_EQ(mapped_normal(map, twice, {0.15f, 0.105f}), mapped_normal(map, once, {0.3f, 0.21f}));
}

TEST(NormalMap, PngReadsBackWithTheBottomRowAtVZero) {
    TempFolder folder;
    Image image(1, 2);
    const std::uint8_t top[4] = {255, 128, 128, 255}, bottom[4] = {128, 128, 255, 255};
    std::copy_n(top, 4, image.at(0, 0));
    std::copy_n(bottom, 4, image.at(0, 1));
    const auto path = folder.path() / "map.png";
    ASSERT_FALSE(write_png(path, image));
    std::string error;
    const auto map = load_normal_map_png(path, error);
    ASSERT_TRUE(map) << error;
    EXPECT_GT(map->texel(0, 0).z, 0.99f) << "row 0 (v = 0) is the PNG's bottom row";
    EXPECT_GT(map->texel(0, 1).x, 0.7f);
    EXPECT_NEAR(glm::length(map->texel(0, 1)), 1.0f, 1e-5f);
}

TEST(NormalMap, FilesThatAreNoNormalMapsAreRefusedSayingWhy) {
    TempFolder folder;
    std::string error;
    EXPECT_FALSE(load_normal_map_png(folder.path() / "missing.png", error));
    EXPECT_NE(error.find("no such file"), std::string::npos) << error;
    EXPECT_NE(error.find("bumps"), std::string::npos) << "the message says what is accepted: " << error;

    const auto text = folder.path() / "text.png";
    { std::ofstream(text) << "not a png"; }
    EXPECT_FALSE(load_normal_map_png(text, error));
    EXPECT_NE(error.find("cannot be read as a PNG"), std::string::npos) << error;

    Image photo(3, 1);
    for (int x = 0; x < 3; ++x) {
        const std::uint8_t p[4] = {200, 150, std::uint8_t(x == 2 ? 40 : 255), 255};
        std::copy_n(p, 4, photo.at(x, 0));
    }
    const auto photo_path = folder.path() / "photo.png";
    ASSERT_FALSE(write_png(photo_path, photo));
    EXPECT_FALSE(load_normal_map_png(photo_path, error));
    EXPECT_NE(error.find("column 2, row 0"), std::string::npos) << error;
    EXPECT_NE(error.find("blue 40"), std::string::npos) << error;
}

TEST(NormalMap, AMeshWithoutTextureCoordinatesIsRefusedOnlyWhenAsked) {
    const ObjLoadResult loaded = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "flat.obj");
    ASSERT_TRUE(loaded.mesh);
    LabState s;
    s.mesh = "flat.obj";
    EXPECT_TRUE(normal_map_errors(s, *loaded.mesh).empty());
    s.normal_map.source = "bricks";
    auto errors = normal_map_errors(s, *loaded.mesh);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("'flat.obj': has no texture coordinates"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("normal_map=bricks needs them"), std::string::npos) << errors[0];
    s.normal_map.source = "none";
    s.space = Space::Tangent;
    errors = normal_map_errors(s, *loaded.mesh);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("space=tangent needs them"), std::string::npos) << errors[0];
    EXPECT_TRUE(normal_map_errors(s, make_builtin_mesh("sphere", 8)).empty());
}

TEST(NormalMap, TheFourSpacesLightTheBumpySphereAlikeAndClipDoesNot) {
    const Mesh mesh = make_builtin_mesh("sphere", 48);
    const LabState eye = bumpy_sphere(Space::Eye);
    EXPECT_LT(largest_difference(eye, bumpy_sphere(Space::Object), mesh), 1e-4f);
    EXPECT_LT(largest_difference(eye, bumpy_sphere(Space::World), mesh), 1e-4f);
    // Tangent space interpolates l and v instead of the normal's frame: close, not equal.
    EXPECT_LT(largest_difference(eye, bumpy_sphere(Space::Tangent), mesh), 0.03f);
    EXPECT_GT(largest_difference(eye, bumpy_sphere(Space::Clip), mesh), 0.1f);
    LabState plain = eye;
    plain.normal_map.source = "none";
    EXPECT_GT(largest_difference(eye, plain, mesh), 0.1f) << "the map changes nothing";
}

TEST(NormalMap, WithoutTbnTheMapsNormalFacesTheSpacesZ) {
    const Mesh mesh = make_builtin_mesh("sphere", 48);
    LabState wrong = bumpy_sphere(Space::Eye);
    wrong.mistake.map_without_tbn = true;
    EXPECT_GT(largest_difference(bumpy_sphere(Space::Eye), wrong, mesh), 0.2f);
    // In tangent space the map's normal is where it belongs: the mistake is no mistake there.
    LabState tangent = bumpy_sphere(Space::Tangent);
    LabState tangent_wrong = tangent;
    tangent_wrong.mistake.map_without_tbn = true;
    EXPECT_EQ(largest_difference(tangent, tangent_wrong, mesh), 0.0f);
}

// The bumps bulge out: with tiling 4 one bump is centred at u = v - 0.5 = 1/16 (azimuth 22.5°,
// 11.25° above the equator); a point above it (along +B, up) leans up, one right of it (along +T,
// towards +x) leans right, compared with the sphere's own normal.
TEST(NormalMap, BumpsLeanOutwardsAlongTAndB) {
    const Mesh mesh = make_builtin_mesh("sphere", 64);
    LabState s;
    s.space = Space::World;
    s.normal_map.source = "bumps";
    const auto normal_at = [&](float azimuth, float elevation) {
        const float a = glm::radians(azimuth), e = glm::radians(elevation);
        const glm::vec3 p(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
        const auto hit = closest_surface_point(mesh, p);
        return std::pair(shade_surface(s, make_lighting_frame(s, 1.0f), mesh, hit->triangle, hit->barycentric).n, p);
    };
    const auto [above, p_above] = normal_at(22.5f, 16.0f);
    EXPECT_GT(above.y - p_above.y, 0.1f);
    const auto [right, p_right] = normal_at(27.5f, 11.25f);
    const glm::vec3 t(std::cos(glm::radians(27.5f)), 0.0f, -std::sin(glm::radians(27.5f)));  // the way u grows
    EXPECT_GT(glm::dot(right - p_right, t), 0.1f);
}
