// Tests of OBJ loading: the accepted forms give the right mesh, and each malformed file gives its
// exact message with its line number.
#include "core/obj_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>
#include <tuple>

namespace shadelab {
namespace {

const std::string kData = std::string(SHADELAB_TEST_DATA) + "/obj/";

void expect_vec3_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

Mesh parse_ok(std::string_view text) {
    ObjLoadResult result = parse_obj(text, "test.obj");
    EXPECT_TRUE(result.errors.empty()) << (result.errors.empty() ? "" : result.errors.front());
    return result.mesh.value_or(Mesh{});
}

std::vector<std::string> parse_errors(std::string_view text) {
    const ObjLoadResult result = parse_obj(text, "test.obj");
    EXPECT_FALSE(result.mesh.has_value());
    return result.errors;
}

TEST(ObjLoaderTest, CubeKeepsItsFaceNormalsAndSplitsVertices) {
    const ObjLoadResult result = load_obj(kData + "cube.obj");
    ASSERT_TRUE(result.errors.empty()) << result.errors.front();
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.positions.size(), 24u);  // 8 corners x 3 faces each
    EXPECT_EQ(mesh.triangles.size(), 12u);
    std::set<std::tuple<float, float, float>> normals;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 v = mesh.triangles[t];
        for (unsigned i : {v.x, v.y, v.z}) expect_vec3_near(mesh.normals[i], mesh.face_normal(t));
        normals.emplace(mesh.normals[v.x].x, mesh.normals[v.x].y, mesh.normals[v.x].z);
    }
    EXPECT_EQ(normals.size(), 6u);
    // (0..2)^3, centred and scaled to radius 1: every coordinate is +-1/sqrt(3).
    for (const glm::vec3& p : mesh.positions) {
        expect_vec3_near(glm::abs(p), glm::vec3(1.0f / std::sqrt(3.0f)));
    }
}

TEST(ObjLoaderTest, QuadBecomesTwoTrianglesWithAreaWeightedNormals) {
    const Mesh mesh = parse_ok("v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4\n");
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(mesh.triangles[1], glm::uvec3(0, 2, 3));
    ASSERT_EQ(mesh.positions.size(), 4u);
    const float s = 1.0f / std::sqrt(2.0f);
    expect_vec3_near(mesh.positions[0], {-s, -s, 0});
    expect_vec3_near(mesh.positions[2], {s, s, 0});
    for (const glm::vec3& n : mesh.normals) expect_vec3_near(n, {0, 0, 1});
}

TEST(ObjLoaderTest, PolygonIsFanTriangulated) {
    const Mesh mesh = parse_ok("v 1 0 0\nv 0 1 0\nv -1 0 0\nv -1 -1 0\nv 1 -1 0\nf 1 2 3 4 5\n");
    ASSERT_EQ(mesh.triangles.size(), 3u);
    EXPECT_EQ(mesh.triangles[2], glm::uvec3(0, 3, 4));
}

TEST(ObjLoaderTest, NegativeIndicesCountBackFromTheLatestVertex) {
    const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvn 1 0 0\n";
    const Mesh relative = parse_ok(vertices + "f -4 -3 -2\nf -4//-2 -3//-1 -1//-1\n");
    const Mesh absolute = parse_ok(vertices + "f 1 2 3\nf 1//1 2//2 4//2\n");
    EXPECT_EQ(relative.positions, absolute.positions);
    EXPECT_EQ(relative.normals, absolute.normals);
    EXPECT_EQ(relative.triangles, absolute.triangles);
    // Relative to the vertices defined so far, not to the whole file.
    const Mesh later = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\n");
    EXPECT_EQ(later.positions.size(), 3u);
}

TEST(ObjLoaderTest, EveryCornerFormIsRead) {
    const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";
    for (const char* face : {"f 1 2 3", "f 1/1 2/2 3/3", "f 1//1 2//1 3//1", "f 1/1/1 2/2/1 3/3/1"}) {
        SCOPED_TRACE(face);
        const Mesh mesh = parse_ok(head + face + "\n");
        ASSERT_EQ(mesh.triangles.size(), 1u);
        for (const glm::vec3& n : mesh.normals) expect_vec3_near(n, {0, 0, 1});
    }
}

TEST(ObjLoaderTest, IgnoredStatementsCommentsAndCrlfAreAccepted) {
    const ObjLoadResult result = load_obj(kData + "quad_crlf.obj");
    ASSERT_TRUE(result.errors.empty()) << result.errors.front();
    EXPECT_EQ(result.mesh->triangles.size(), 2u);
    EXPECT_EQ(result.mesh->positions.size(), 4u);
}

TEST(ObjLoaderTest, ByteOrderMarkIsSkipped) {
    EXPECT_EQ(parse_ok("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").triangles.size(), 1u);
}

TEST(ObjLoaderTest, GivenNormalsAreUsedAsGivenButNormalised) {
    // The normal (0, 5, 0) is not the face's, but the file says so: it is kept, at unit length.
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 5 0\nf 1//1 2//1 3//1\n");
    for (const glm::vec3& n : mesh.normals) expect_vec3_near(n, {0, 1, 0});
}

TEST(ObjLoaderTest, VerticesAreSplitPerPositionAndNormal) {
    // Position 1 with normal 1, with normal 2, and with none; position 2 and 3 shared.
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 1 0\n"
                               "f 1//1 2 3\nf 1//2 3 2\nf 1 2 3\nf 1//1 2 3\n");
    EXPECT_EQ(mesh.positions.size(), 5u);
    EXPECT_EQ(mesh.triangles.size(), 4u);
    EXPECT_EQ(mesh.triangles[3], mesh.triangles[0]);
    expect_vec3_near(mesh.normals[mesh.triangles[0].x], {0, 0, 1});
    expect_vec3_near(mesh.normals[mesh.triangles[1].x], {0, 1, 0});
}

TEST(ObjLoaderTest, CornersWithoutNormalsGetAreaWeightedNormals) {
    // A roof: two triangles meeting at the ridge (vertices 1 and 2) at 90 degrees, one of twice
    // the area of the other, facing +x+y and -x+y.
    const Mesh mesh = parse_ok("v 0 1 -1\nv 0 1 1\nv 2 -1 0\nv -1 0 0\nf 1 2 3\nf 2 1 4\n");
    ASSERT_EQ(mesh.positions.size(), 4u);
    const glm::vec3 big = glm::normalize(glm::vec3(1, 1, 0));
    const glm::vec3 small = glm::normalize(glm::vec3(-1, 1, 0));
    expect_vec3_near(mesh.normals[0], glm::normalize(2.0f * big + small));
    expect_vec3_near(mesh.normals[1], glm::normalize(2.0f * big + small));
    expect_vec3_near(mesh.normals[2], big);
    expect_vec3_near(mesh.normals[3], small);
}

TEST(ObjLoaderTest, TextureCoordinatesGiveATangentFrame) {
    // The quad in the xy plane facing +z, u growing along +x and v along +y.
    const ObjLoadResult result = load_obj(kData + "quad_crlf.obj");
    ASSERT_TRUE(result.mesh.has_value());
    const Mesh& mesh = *result.mesh;
    ASSERT_TRUE(mesh.has_tangent_frame());
    ASSERT_EQ(mesh.texcoords.size(), 4u);
    EXPECT_EQ(mesh.texcoords[2], glm::vec2(1, 1));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        expect_vec3_near(glm::vec3(mesh.tangents[i]), {1, 0, 0});
        EXPECT_EQ(mesh.tangents[i].w, 1.0f);
        expect_vec3_near(mesh.bitangent(i), {0, 1, 0});
    }
}

TEST(ObjLoaderTest, AMirroredTextureKeepsItsHandedness) {
    // u grows along -x, v along +y: T = -x, and n x T = -y points against v, so s = -1, B = +y.
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 1 0\nvt 0 0\nvt 1 1 0.5\nf 1/1 2/2 3/3\n");
    ASSERT_TRUE(mesh.has_tangent_frame());
    for (std::size_t i = 0; i < 3; ++i) {
        expect_vec3_near(glm::vec3(mesh.tangents[i]), {-1, 0, 0});
        EXPECT_EQ(mesh.tangents[i].w, -1.0f);
        expect_vec3_near(mesh.bitangent(i), {0, 1, 0});
    }
}

TEST(ObjLoaderTest, VerticesAreSplitPerTextureCoordinates) {
    // Position 1 with vt 1 and with vt 4 (a seam): two vertices.
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
                               "f 1/1 2/2 3/3\nf 1/4 4/3 2/2\n");
    EXPECT_EQ(mesh.positions.size(), 5u);
    EXPECT_EQ(mesh.texcoords[mesh.triangles[1].x], glm::vec2(0.5f, 0.5f));
    EXPECT_EQ(mesh.texcoords[mesh.triangles[0].x], glm::vec2(0.0f, 0.0f));
}

TEST(ObjLoaderTest, WithoutTextureCoordinatesEverywhereThereIsNoTangentFrame) {
    for (const char* faces : {"f 1 2 3\n", "f 1/1 2/2 3/3\nf 1 3 4\n"}) {
        SCOPED_TRACE(faces);
        const Mesh mesh = parse_ok(std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nvt 0 0\nvt 1 0\nvt 0 1\n") +
                                   faces);
        EXPECT_FALSE(mesh.triangles.empty());
        EXPECT_FALSE(mesh.has_tangent_frame());
        EXPECT_TRUE(mesh.texcoords.empty());
    }
}

TEST(ObjLoaderTest, TextureCoordinatesWithoutAreaStillGiveAUnitFrame) {
    // All three corners share one (u, v): no direction of u or v, so any T perpendicular to n.
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.5\nf 1/1 2/1 3/1\n");
    ASSERT_TRUE(mesh.has_tangent_frame());
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(glm::length(glm::vec3(mesh.tangents[i])), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::vec3(mesh.tangents[i]), mesh.normals[i]), 0.0f, 1e-6f);
    }
}

TEST(ObjLoaderTest, MalformedTextureCoordinatesAreErrors) {
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_EQ(parse_errors(v + "vt\nf 1 2 3\n"),
              std::vector<std::string>{"test.obj:4: 'vt' needs 1 to 3 numbers, got '' (u, optionally v and w)"});
    EXPECT_EQ(parse_errors(v + "vt 1 2 3 4\nf 1 2 3\n"),
              std::vector<std::string>{"test.obj:4: 'vt' needs 1 to 3 numbers, got '1 2 3 4' (u, optionally v and w)"});
    EXPECT_EQ(
        parse_errors(v + "vt 0 inf\nf 1 2 3\n"),
        std::vector<std::string>{"test.obj:4: 'vt' coordinates must be finite, got '0 inf' (u, optionally v and w)"});
    EXPECT_EQ(parse_errors(v + "vt 0 0\nf 1/1 2/2 3/1\n"),
              std::vector<std::string>{"test.obj:5: 'vt' index 2 is out of range: 1 'vt' line comes before it "
                                       "(accepted: 1, or -1 counting back)"});
}

TEST(ObjLoaderTest, EachMalformedFileGivesItsExactMessage) {
    const std::string corner_forms = " (v, v/vt, v//vn or v/vt/vn, with whole-number indices)";
    const std::string after_three_v = " is out of range: 3 'v' lines come before it "
                                      "(accepted: 1 to 3, or -1 to -3 counting back)";
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"bad_number.obj", {":3: 'v' needs 3 numbers, got 'a b' (x y z, optionally followed by w or r g b)"}},
        {"index_zero.obj", {":4: index 0 is invalid: OBJ indices start at 1 (or are negative)"}},
        {"index_out_of_range.obj", {":4: 'v' index 9" + after_three_v, ":5: 'v' index -4" + after_three_v}},
        {"two_corners.obj",
         {":3: 'f' needs at least 3 corners, got 2 "
          "(e.g. 'f 1 2 3'; polygons with more corners are split into triangles)"}},
        {"missing_normal.obj",
         {":5: 'vn' index 2 is out of range: 1 'vn' line comes before it "
          "(accepted: 1, or -1 counting back)"}},
        {"unknown_keyword.obj",
         {":4: unknown keyword 'cstype' "
          "(accepted: v, vt, vn, f; ignored: o, g, s, usemtl, mtllib, l, p)"}},
        {"no_faces.obj", {": no faces (an OBJ mesh needs 'f' lines, e.g. 'f 1 2 3')"}},
        {"not_finite.obj",
         {":1: 'v' coordinates must be finite, got 'nan 0 0' (x y z)",
          ":2: 'v' coordinates must be finite, got '0 inf 0' (x y z)",
          ":3: 'v' coordinates must be finite, got '0 0 1e39' (x y z)"}},
        {"zero_normal.obj", {":4: 'vn' '0 0 0' has no direction (a normal needs x y z, not all zero)"}},
        {"malformed_corner.obj",
         {":4: face corner '1/1/1/1' is malformed" + corner_forms, ":5: face corner '1//' is malformed" + corner_forms,
          ":6: 'v' index 'x' is not a whole number" + corner_forms}},
    };
    for (const auto& [file, messages] : cases) {
        std::vector<std::string> expected;
        for (const std::string& m : messages) expected.push_back(kData + file + m);
        const ObjLoadResult result = load_obj(kData + file);
        EXPECT_FALSE(result.mesh.has_value()) << file;
        EXPECT_EQ(result.errors, expected) << file;
    }
}

TEST(ObjLoaderTest, MoreErrorsThanTheCapAreCounted) {
    std::string text;
    for (int i = 0; i < 30; ++i) text += "v 1 2\n";
    text += "f 1 2 3\n";
    const std::vector<std::string> errors = parse_errors(text);
    ASSERT_EQ(errors.size(), kMaxObjErrors + 1);
    EXPECT_EQ(errors[19], "test.obj:20: 'v' needs 3 numbers, got '1 2' "
                          "(x y z, optionally followed by w or r g b)");
    EXPECT_EQ(errors[20], "test.obj: ... and 10 more errors");
}

TEST(ObjLoaderTest, NoFacesAfterTheCapIsCountedAmongTheMore) {
    // Found by fuzz_obj: 25 bad lines and no face gave 20 errors, "no faces" and then the count.
    std::string text;
    for (int i = 0; i < 25; ++i) text += "v 1 2\n";
    const std::vector<std::string> errors = parse_errors(text);
    ASSERT_EQ(errors.size(), kMaxObjErrors + 1);
    EXPECT_EQ(errors[20], "test.obj: ... and 6 more errors");
}

TEST(ObjLoaderTest, UnreadableFilesSayWhy) {
    EXPECT_EQ(load_obj(kData + "missing.obj").errors,
              std::vector<std::string>{kData + "missing.obj: cannot open: No such file or directory"});
    EXPECT_EQ(load_obj(kData).errors,
              std::vector<std::string>{kData + ": cannot open: it is a directory, not an OBJ file"});
    EXPECT_EQ(parse_errors(""),
              std::vector<std::string>{"test.obj: no faces (an OBJ mesh needs 'f' lines, e.g. 'f 1 2 3')"});
}

TEST(ObjLoaderTest, LongQuotedTextIsCut) {
    const std::vector<std::string> errors = parse_errors(std::string(1000, 'x') + "\nf 1 2 3\n");
    ASSERT_FALSE(errors.empty());
    EXPECT_EQ(errors[0], "test.obj:1: unknown keyword '" + std::string(80, 'x') +
                             "…' (accepted: v, vt, vn, f; ignored: o, g, s, usemtl, mtllib, l, p)");
}

TEST(ObjLoaderTest, LargeGridLoadsInOnePass) {
    constexpr int kSide = 200;  // 40 000 vertices, about 80 000 triangles
    std::string text;
    for (int j = 0; j < kSide; ++j) {
        for (int i = 0; i < kSide; ++i) text += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\n";
    }
    for (int j = 0; j + 1 < kSide; ++j) {
        for (int i = 0; i + 1 < kSide; ++i) {
            const int a = j * kSide + i + 1;
            text += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + kSide + 1) + " " +
                    std::to_string(a + kSide) + "\n";
        }
    }
    const Mesh mesh = parse_ok(text);
    EXPECT_EQ(mesh.positions.size(), static_cast<std::size_t>(kSide * kSide));
    EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(2 * (kSide - 1) * (kSide - 1)));
    EXPECT_NEAR(mesh.bounding_radius(), 1.0f, 1e-5f);
}

TEST(ObjLoaderTest, DamagedFilesNeverCrashOrGiveNaN) {
    // A small valid file with random bytes overwritten: either errors and no mesh, or a mesh
    // that is finite with unit normals.
    const std::string original = "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 2\nvn 0 0 -1\nvn 1 1 0\n"
                                 "f 1//1 2//1 3//2 4//2\nf -1 -2 -3\n";
    const std::string alphabet = "0123456789-+./ eEnaifvtx#\n\t";
    std::mt19937 random(12345);
    for (int trial = 0; trial < 2000; ++trial) {
        std::string text = original;
        for (int k = 0; k < 3; ++k) {
            text[random() % text.size()] = alphabet[random() % alphabet.size()];
        }
        const ObjLoadResult result = parse_obj(text, "damaged.obj");
        ASSERT_EQ(result.mesh.has_value(), result.errors.empty()) << text;
        if (!result.mesh) continue;
        for (const glm::vec3& p : result.mesh->positions) {
            ASSERT_TRUE(std::isfinite(glm::length(p))) << text;
        }
        for (const glm::vec3& n : result.mesh->normals) {
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << text;
        }
    }
}

}  // namespace
}  // namespace shadelab
