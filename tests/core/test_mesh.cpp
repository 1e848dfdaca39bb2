// Tests of the Mesh type, area-weighted normals, fitting to the unit sphere, the built-in shapes
// and the teapot: counts from the formulas, unit normals, outward winding, and tangent frames that
// are orthonormal and follow each shape's texture coordinates.
#include "core/mesh.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace shadelab {
namespace {

glm::vec3 centroid(const Mesh& mesh, std::size_t t) {
    const glm::uvec3& i = mesh.triangles[t];
    return (mesh.positions[i.x] + mesh.positions[i.y] + mesh.positions[i.z]) / 3.0f;
}

void expect_vec3_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// Indices in range, one unit normal per vertex, no triangle without area.
void expect_well_formed(const Mesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_FALSE(mesh.triangles.empty());
    for (const glm::uvec3& t : mesh.triangles) {
        ASSERT_LT(std::max({t.x, t.y, t.z}), mesh.positions.size());
    }
    for (const glm::vec3& n : mesh.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        ASSERT_NEAR(glm::length(mesh.face_normal(t)), 1.0f, 1e-5f) << "triangle " << t;
    }
}

// The first triangle that a ray o + t d (t > 0) hits, or -1 (Moller-Trumbore).
long first_hit(const Mesh& mesh, const glm::vec3& o, const glm::vec3& d) {
    long best = -1;
    float best_t = std::numeric_limits<float>::max();
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
        const glm::vec3& a = mesh.positions[mesh.triangles[k].x];
        const glm::vec3 e1 = mesh.positions[mesh.triangles[k].y] - a;
        const glm::vec3 e2 = mesh.positions[mesh.triangles[k].z] - a;
        const glm::vec3 p = glm::cross(d, e2);
        const float det = glm::dot(e1, p);
        if (std::fabs(det) < 1e-12f) continue;
        const glm::vec3 s = o - a;
        const float u = glm::dot(s, p) / det;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(d, q) / det;
        const float t = glm::dot(e2, q) / det;
        if (u >= 0 && v >= 0 && u + v <= 1 && t > 0 && t < best_t) {
            best = static_cast<long>(k);
            best_t = t;
        }
    }
    return best;
}

// Of the surface seen from outside, along a grid of rays from each of 26 directions, the fraction
// that faces the viewer. 1 for a closed mesh with outward winding.
float front_facing_fraction(const Mesh& mesh, int grid) {
    const auto offset = [grid](int k) {  // k-th of grid cell centres across [-1.1, 1.1]
        return 1.1f * (2.0f * (static_cast<float>(k) + 0.5f) / static_cast<float>(grid) - 1.0f);
    };
    int front = 0, seen = 0;
    for (int x = -1; x <= 1; ++x) {
        for (int y = -1; y <= 1; ++y) {
            for (int z = -1; z <= 1; ++z) {
                if (x == 0 && y == 0 && z == 0) continue;
                const glm::vec3 d = -glm::normalize(glm::vec3(x, y, z));
                const glm::vec3 up = std::fabs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
                const glm::vec3 right = glm::normalize(glm::cross(d, up));
                const glm::vec3 down = glm::cross(d, right);
                for (int i = 0; i < grid; ++i) {
                    for (int j = 0; j < grid; ++j) {
                        const glm::vec3 origin = -3.0f * d + offset(i) * right + offset(j) * down;
                        const long hit = first_hit(mesh, origin, d);
                        if (hit < 0) continue;
                        ++seen;
                        const glm::vec3 n = mesh.face_normal(static_cast<std::size_t>(hit));
                        front += glm::dot(n, d) < 0.0f;
                    }
                }
            }
        }
    }
    return static_cast<float>(front) / static_cast<float>(std::max(seen, 1));
}

// The teapot's highest point, the top of the lid's knob, on its axis.
glm::vec3 knob_top(const Mesh& mesh) {
    return *std::max_element(mesh.positions.begin(), mesh.positions.end(),
                             [](glm::vec3 a, glm::vec3 b) { return a.y < b.y; });
}

Mesh one_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return Mesh{{a, b, c}, {glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)}, {{0, 1, 2}}};
}

TEST(MeshTest, FaceNormalFollowsTheWinding) {
    expect_vec3_near(one_triangle({0, 0, 0}, {2, 0, 0}, {0, 3, 0}).face_normal(0), {0, 0, 1});
    expect_vec3_near(one_triangle({0, 0, 0}, {0, 3, 0}, {2, 0, 0}).face_normal(0), {0, 0, -1});
    expect_vec3_near(one_triangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2}).face_normal(0), {0, 0, 0});
}

TEST(MeshTest, BoundingRadiusIsTheFarthestVertex) {
    EXPECT_FLOAT_EQ(one_triangle({0, 0, 0}, {3, 4, 0}, {-1, 0, 0}).bounding_radius(), 5.0f);
}

TEST(MeshTest, AreaWeightedNormalsWeighEachFaceByItsArea) {
    // Vertex 0 is shared by a triangle of area 2 facing +z and one of area 1/2 facing +y: the sum
    // of the cross products is (0, 1, 4), where an unweighted mean would give (0, 1, 1).
    Mesh mesh{{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {1, 0, 0}}, {}, {{0, 1, 2}, {0, 3, 4}}};
    compute_area_weighted_normals(mesh);
    ASSERT_EQ(mesh.normals.size(), 5u);
    expect_vec3_near(mesh.normals[0], glm::normalize(glm::vec3(0, 1, 4)));
    expect_vec3_near(mesh.normals[1], {0, 0, 1});
    expect_vec3_near(mesh.normals[3], {0, 1, 0});
}

TEST(MeshTest, AreaWeightedNormalOfAVertexWithoutAreaIsStillUnit) {
    Mesh mesh = one_triangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
    mesh.positions.emplace_back(5, 5, 5);  // on no triangle at all
    mesh.normals.clear();
    compute_area_weighted_normals(mesh);
    ASSERT_EQ(mesh.normals.size(), 4u);
    for (const glm::vec3& n : mesh.normals) expect_vec3_near(n, {0, 0, 1});
}

TEST(MeshTest, FitUnitSphereCentresTheBoundingBoxAndScales) {
    Mesh mesh = one_triangle({1, 1, 1}, {3, 1, 1}, {1, 5, 1});  // box centre (2, 3, 1)
    fit_unit_sphere(mesh);
    const float s = 1.0f / std::sqrt(5.0f);
    expect_vec3_near(mesh.positions[0], s * glm::vec3(-1, -2, 0));
    expect_vec3_near(mesh.positions[1], s * glm::vec3(1, -2, 0));
    expect_vec3_near(mesh.positions[2], s * glm::vec3(-1, 2, 0));
    EXPECT_NEAR(mesh.bounding_radius(), 1.0f, 1e-6f);
    expect_vec3_near(mesh.normals[0], {0, 0, 1});
}

TEST(MeshTest, FitUnitSphereTakesAnyFiniteCoordinates) {
    Mesh mesh = one_triangle({-3e38f, 0, 0}, {3e38f, 0, 0}, {0, 3e38f, 0});
    fit_unit_sphere(mesh);
    EXPECT_NEAR(mesh.bounding_radius(), 1.0f, 1e-6f);
    compute_area_weighted_normals(mesh);
    expect_vec3_near(mesh.normals[2], {0, 0, 1});
}

TEST(MeshTest, FitUnitSphereOnlyCentresASinglePoint) {
    Mesh mesh = one_triangle({2, 2, 2}, {2, 2, 2}, {2, 2, 2});
    fit_unit_sphere(mesh);
    for (const glm::vec3& p : mesh.positions) expect_vec3_near(p, {0, 0, 0});
}

TEST(MeshTest, BuiltinMeshesAreListedInUiOrder) {
    EXPECT_EQ(builtin_mesh_names(), (std::vector<std::string>{"sphere", "torus", "cube", "plane", "teapot"}));
    for (const std::string& name : builtin_mesh_names()) EXPECT_TRUE(is_builtin_mesh(name));
    EXPECT_FALSE(is_builtin_mesh("Sphere"));
    EXPECT_FALSE(is_builtin_mesh(""));
}

TEST(MeshTest, MakeBuiltinMeshCallsTheNamedShape) {
    EXPECT_EQ(make_builtin_mesh("sphere", 16).positions, make_sphere(16).positions);
    EXPECT_EQ(make_builtin_mesh("torus", 16).positions, make_torus(16).positions);
    EXPECT_EQ(make_builtin_mesh("cube", 16).positions, make_cube(16).positions);
    EXPECT_EQ(make_builtin_mesh("plane", 16).positions, make_plane(16).positions);
    EXPECT_EQ(make_builtin_mesh("teapot", 16).positions, make_teapot(16).positions);
}

TEST(ShapeTest, EveryBuiltinMeshIsWellFormedAtEveryTessellation) {
    for (const std::string& name : builtin_mesh_names()) {
        for (int tessellation : {0, 3, 8, 17, 64}) {
            SCOPED_TRACE(name + " " + std::to_string(tessellation));
            const Mesh mesh = make_builtin_mesh(name, tessellation);
            expect_well_formed(mesh);
            EXPECT_LE(mesh.bounding_radius(), std::sqrt(3.0f) + 1e-5f);
        }
    }
}

TEST(ShapeTest, SphereCountsFollowTheTessellation) {
    // s segments, r rings: 2 poles of s vertices + (r-1) rings of s+1 vertices; 2s cap triangles +
    // 2s(r-2) between.
    for (const auto& [tessellation, s, r] : {std::tuple{3, 3, 2}, {8, 8, 4}, {33, 33, 16}}) {
        const Mesh mesh = make_sphere(tessellation);
        EXPECT_EQ(mesh.positions.size(), static_cast<std::size_t>(2 * s + (r - 1) * (s + 1))) << tessellation;
        EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(2 * s * (r - 1))) << tessellation;
    }
}

TEST(ShapeTest, SphereNormalsAreItsPositionsAndFacesPointOutwards) {
    const Mesh mesh = make_sphere(16);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(mesh.positions[i]), 1.0f, 1e-6f);
        expect_vec3_near(mesh.normals[i], mesh.positions[i]);
    }
    expect_vec3_near(mesh.positions.front(), {0, 1, 0});
    expect_vec3_near(mesh.positions.back(), {0, -1, 0});
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        EXPECT_GT(glm::dot(mesh.face_normal(t), centroid(mesh, t)), 0.0f) << "triangle " << t;
    }
}

TEST(ShapeTest, TorusCountsRadiiAndOutwardFaces) {
    const Mesh mesh = make_torus(16);            // 16 around the axis, 8 around the tube
    EXPECT_EQ(mesh.positions.size(), 17u * 9u);  // the seams doubled
    EXPECT_EQ(mesh.triangles.size(), 2u * 16u * 8u);
    EXPECT_EQ(make_torus(4).positions.size(), 5u * 4u);
    // The centre of the tube's cross-section nearest to p.
    const auto tube_centre = [](glm::vec3 p) { return 0.7f * glm::normalize(glm::vec3(p.x, 0, p.z)); };
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        EXPECT_NEAR(glm::length(p - tube_centre(p)), 0.3f, 1e-5f);
        expect_vec3_near(mesh.normals[i], (p - tube_centre(p)) / 0.3f);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 c = centroid(mesh, t);
        EXPECT_GT(glm::dot(mesh.face_normal(t), c - tube_centre(c)), 0.0f) << "triangle " << t;
    }
}

TEST(ShapeTest, CubeFacesAreFlatGridsWithHardEdges) {
    for (const auto& [tessellation, n] : {std::pair{8, 1}, {16, 2}, {33, 4}}) {
        const Mesh mesh = make_cube(tessellation);
        EXPECT_EQ(mesh.positions.size(), static_cast<std::size_t>(6 * (n + 1) * (n + 1)));
        EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(12 * n * n));
    }
    const Mesh mesh = make_cube(16);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 n = mesh.normals[i];
        EXPECT_FLOAT_EQ(std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z), 1.0f);  // an axis
        EXPECT_FLOAT_EQ(glm::dot(mesh.positions[i], n), 0.6f);                    // on its face
        EXPECT_LE(
            std::max({std::fabs(mesh.positions[i].x), std::fabs(mesh.positions[i].y), std::fabs(mesh.positions[i].z)}),
            0.6f);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (unsigned v : {mesh.triangles[t].x, mesh.triangles[t].y, mesh.triangles[t].z}) {
            expect_vec3_near(mesh.face_normal(t), mesh.normals[v]);
        }
        EXPECT_GT(glm::dot(mesh.face_normal(t), centroid(mesh, t)), 0.0f);
    }
}

TEST(ShapeTest, PlaneIsTheSquareFacingPlusZ) {
    const Mesh mesh = make_plane(24);  // n = 3
    EXPECT_EQ(mesh.positions.size(), 16u);
    EXPECT_EQ(mesh.triangles.size(), 18u);
    EXPECT_EQ(make_plane(1).triangles.size(), 2u);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        EXPECT_EQ(mesh.positions[i].z, 0.0f);
        EXPECT_LE(std::max(std::fabs(mesh.positions[i].x), std::fabs(mesh.positions[i].y)), 1.0f);
        expect_vec3_near(mesh.normals[i], {0, 0, 1});
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        expect_vec3_near(mesh.face_normal(t), {0, 0, 1});
    }
    EXPECT_EQ(mesh.bounding_radius(), std::sqrt(2.0f));
}

TEST(ShapeTest, ClosedShapesSeenFromOutsideShowOnlyFrontFaces) {
    EXPECT_EQ(front_facing_fraction(make_sphere(12), 12), 1.0f);
    EXPECT_EQ(front_facing_fraction(make_torus(12), 12), 1.0f);
    EXPECT_EQ(front_facing_fraction(make_cube(16), 12), 1.0f);
}

// dp/du and dp/dv of a triangle from its corners' texture coordinates: e1 = du1 dp/du + dv1 dp/dv,
// e2 likewise, solved for both (zero when the texture coordinates span no area).
std::pair<glm::vec3, glm::vec3> texture_derivatives(const Mesh& mesh, std::size_t triangle) {
    const glm::uvec3 t = mesh.triangles[triangle];
    const glm::vec3 e1 = mesh.positions[t.y] - mesh.positions[t.x], e2 = mesh.positions[t.z] - mesh.positions[t.x];
    const glm::vec2 w1 = mesh.texcoords[t.y] - mesh.texcoords[t.x], w2 = mesh.texcoords[t.z] - mesh.texcoords[t.x];
    const float det = w1.x * w2.y - w2.x * w1.y;
    if (std::fabs(det) < 1e-12f) return {glm::vec3(0.0f), glm::vec3(0.0f)};
    return {(w2.y * e1 - w1.y * e2) / det, (w1.x * e2 - w2.x * e1) / det};
}

TEST(TangentFrameTest, EveryBuiltinMeshHasAnOrthonormalFrameThatFollowsItsTextureCoordinates) {
    for (const std::string& name : builtin_mesh_names()) {
        for (int tessellation : {0, 8, 16, 17, 64}) {
            SCOPED_TRACE(name + " " + std::to_string(tessellation));
            const Mesh mesh = make_builtin_mesh(name, tessellation);
            ASSERT_TRUE(mesh.has_tangent_frame());
            ASSERT_EQ(mesh.texcoords.size(), mesh.positions.size());
            ASSERT_EQ(mesh.tangents.size(), mesh.positions.size());
            for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
                const glm::vec3 t(mesh.tangents[i]), b = mesh.bitangent(i), n = mesh.normals[i];
                ASSERT_NEAR(glm::length(t), 1.0f, 1e-5f) << "vertex " << i;
                ASSERT_NEAR(glm::dot(t, n), 0.0f, 1e-5f) << "vertex " << i;
                ASSERT_EQ(std::fabs(mesh.tangents[i].w), 1.0f) << "vertex " << i;
                ASSERT_NEAR(glm::length(b), 1.0f, 1e-5f) << "vertex " << i;
                ASSERT_NEAR(glm::dot(b, t), 0.0f, 1e-5f) << "vertex " << i;
                // Every built-in parametrisation is right-handed: T x B = n.
                expect_vec3_near(glm::cross(t, b), n);
            }
            // At each corner of each triangle T points the way u grows there, B the way v grows (where
            // the triangles are fine enough to follow the surface: a torus tube of 3 sides is not, nor
            // the teapot's spout sampled 4 x 4 or 5 x 5 a patch).
            if (tessellation < (name == "teapot" ? 64 : 16)) continue;
            for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
                const auto [dp_du, dp_dv] = texture_derivatives(mesh, k);
                for (int c = 0; c < 3; ++c) {
                    const unsigned i = mesh.triangles[k][c];
                    ASSERT_GT(glm::dot(glm::vec3(mesh.tangents[i]), dp_du), 0.0f)
                        << "triangle " << k << " vertex " << i;
                    ASSERT_GT(glm::dot(mesh.bitangent(i), dp_dv), 0.0f) << "triangle " << k << " vertex " << i;
                }
            }
        }
    }
}

TEST(TangentFrameTest, TheSphereHasTheAnalyticFrameOfItsParametrisation) {
    // p = (sin theta sin phi, cos theta, sin theta cos phi), u = phi / 2 pi, v = 1 - theta / pi:
    // T = dp/dphi / |dp/dphi| = (cos phi, 0, -sin phi), B = -dp/dtheta = (-cos theta sin phi,
    // sin theta, -cos theta cos phi), s = +1.
    const Mesh mesh = make_sphere(32);
    int checked = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        const float sin_theta = std::hypot(p.x, p.z);
        if (sin_theta < 1e-6f) continue;  // a pole: no one phi
        const float theta = std::acos(p.y), phi = std::atan2(p.x, p.z);
        SCOPED_TRACE("vertex " + std::to_string(i));
        expect_vec3_near(glm::vec3(mesh.tangents[i]), {std::cos(phi), 0.0f, -std::sin(phi)});
        EXPECT_EQ(mesh.tangents[i].w, 1.0f);
        expect_vec3_near(mesh.bitangent(i),
                         {-std::cos(theta) * std::sin(phi), std::sin(theta), -std::cos(theta) * std::cos(phi)});
        EXPECT_NEAR(mesh.texcoords[i].y, 1.0f - theta / glm::pi<float>(), 1e-5f);
        const float u = phi / glm::two_pi<float>();
        const float u_in_turn = u < 0.0f ? u + 1.0f : u;  // atan2 gives -pi .. pi
        // On the seam (phi = 0) the vertex is there twice, with u = 0 and u = 1.
        EXPECT_NEAR(mesh.texcoords[i].x == 1.0f ? 0.0f : mesh.texcoords[i].x, u_in_turn, 1e-5f);
        ++checked;
    }
    EXPECT_EQ(checked, 15 * 33);
}

TEST(TangentFrameTest, TextureCoordinatesDoNotJumpAcrossASeam) {
    // Within every triangle u and v change by at most one segment's or ring's share (at most 1/8
    // here), also where the sphere and the torus close: their last vertices lie on their first, with
    // u (or v) = 1.
    for (const auto& [mesh, most] : {std::pair{make_sphere(16), 1.0f / 8.0f}, {make_torus(16), 1.0f / 8.0f}}) {
        for (const glm::uvec3& t : mesh.triangles) {
            for (int a = 0; a < 3; ++a) {
                const glm::vec2 d = glm::abs(mesh.texcoords[t[a]] - mesh.texcoords[t[(a + 1) % 3]]);
                ASSERT_LE(std::max(d.x, d.y), most + 1e-6f);
            }
        }
    }
}

TEST(TangentFrameTest, TangentFrameIsGramSchmidtWithTheHandedness) {
    const glm::vec3 n(0, 0, 1);
    // dp/du not perpendicular to n: its part along n is removed.
    const glm::vec4 t = tangent_frame(n, {2, 0, 1}, {0, 3, 0});
    expect_vec3_near(glm::vec3(t), {1, 0, 0});
    EXPECT_EQ(t.w, 1.0f);
    EXPECT_EQ(tangent_frame(n, {2, 0, 1}, {0, -3, 0}).w, -1.0f);  // v grows against n x T: mirrored
    // No u direction: T from v's, T = B x n.
    expect_vec3_near(glm::vec3(tangent_frame(n, {0, 0, 0}, {0, 1, 0})), {1, 0, 0});
    expect_vec3_near(glm::vec3(tangent_frame(n, {0, 0, 5}, {0, 1, 0})), {1, 0, 0});
    // Neither: some unit T perpendicular to n.
    const glm::vec4 any = tangent_frame(n, {0, 0, 0}, {0, 0, 0});
    EXPECT_NEAR(glm::length(glm::vec3(any)), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(any), n), 0.0f, 1e-6f);
}

TEST(TeapotTest, CountsFollowTheTessellation) {
    // n x n samples on each of 32 patches, (n-1)^2 quads of 2 triangles; on the 8 patches whose
    // first row collapses to a point (lid knob, bottom centre) one triangle per quad there has no
    // area and is dropped.
    for (const auto& [tessellation, n] : {std::pair{12, 3}, {16, 4}, {40, 10}}) {
        const Mesh mesh = make_teapot(tessellation);
        EXPECT_EQ(mesh.positions.size(), static_cast<std::size_t>(32 * n * n));
        EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(64 * (n - 1) * (n - 1) - 8 * (n - 1)));
    }
}

TEST(TeapotTest, FitsTheUnitSphereYUpWithTheSpoutTowardsPlusX) {
    const Mesh mesh = make_teapot(32);
    EXPECT_NEAR(mesh.bounding_radius(), 1.0f, 1e-5f);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    expect_vec3_near(0.5f * (lo + hi), {0, 0, 0});
    const glm::vec3 size = hi - lo;  // the data: 6.5 long (x), 3.15 high, 4 wide
    EXPECT_NEAR(size.y / size.x, 3.15f / 6.5f, 0.02f);
    EXPECT_NEAR(size.z / size.x, 4.0f / 6.5f, 0.02f);
    // The spout's tip (at +x) and the handle's back (at -x) are both above the middle.
    const auto by_x = [](glm::vec3 a, glm::vec3 b) { return a.x < b.x; };
    EXPECT_GT(std::max_element(mesh.positions.begin(), mesh.positions.end(), by_x)->y, 0.2f);
    EXPECT_GT(std::min_element(mesh.positions.begin(), mesh.positions.end(), by_x)->y, 0.0f);
}

TEST(TeapotTest, NormalsAreUnitAndBodyNormalsPointAwayFromTheAxis) {
    for (int tessellation : {8, 16, 64}) {
        SCOPED_TRACE(tessellation);
        const Mesh mesh = make_teapot(tessellation);
        expect_well_formed(mesh);
        const glm::vec3 axis = knob_top(mesh);
        const std::size_t per_patch = mesh.positions.size() / 32;
        for (std::size_t i = 4 * per_patch; i < 12 * per_patch; ++i) {  // the body's 8 patches
            const glm::vec3 n = mesh.normals[i];
            const glm::vec3 out = mesh.positions[i] - axis;
            EXPECT_GT(n.x * out.x + n.z * out.z, 0.0f) << "vertex " << i;
        }
    }
}

TEST(TeapotTest, FaceNormalsAgreeWithVertexNormals) {
    for (int tessellation : {16, 64}) {
        const Mesh mesh = make_teapot(tessellation);
        std::size_t agree = 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            const glm::uvec3 v = mesh.triangles[t];
            const glm::vec3 f = mesh.face_normal(t);
            agree += glm::dot(f, mesh.normals[v.x]) > 0 && glm::dot(f, mesh.normals[v.y]) > 0 &&
                     glm::dot(f, mesh.normals[v.z]) > 0;
        }
        EXPECT_GT(agree, mesh.triangles.size() * 99 / 100) << tessellation;
    }
}

TEST(TeapotTest, PatchesOfOnePartAgreeWhereTheyMeet) {
    // Patches are not welded: where vertices of neighbouring patches coincide, their normals must
    // agree, or one of the patches is wound the other way. (The handle's and the spout's ends
    // touch the body where the surfaces cross, so only patches of the same part are compared.)
    const auto part = [](std::size_t patch) {
        return patch < 12 || patch >= 28 ? 0 : patch < 16 ? 1 : patch < 20 ? 2 : 3;
    };  // rim, body and bottom; handle; spout; lid
    const Mesh mesh = make_teapot(16);
    const std::size_t per_patch = mesh.positions.size() / 32;
    std::size_t shared = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        for (std::size_t j = i + 1; j < mesh.positions.size(); ++j) {
            if (part(i / per_patch) != part(j / per_patch) ||
                glm::length(mesh.positions[i] - mesh.positions[j]) > 1e-5f) {
                continue;
            }
            ++shared;
            EXPECT_GT(glm::dot(mesh.normals[i], mesh.normals[j]), 0.5f) << i << " and " << j;
        }
    }
    EXPECT_GT(shared, 200u);
}

TEST(TeapotTest, LidKnobFacesUpAndBottomFacesDown) {
    // The vertices on the axis are the knob's top and the bottom's centre, where each patch's
    // first row of control points is one point and the normal comes from next to it.
    const Mesh mesh = make_teapot(16);
    const glm::vec3 axis = knob_top(mesh);
    int on_axis = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        if (std::hypot(p.x - axis.x, p.z - axis.z) > 1e-5f) continue;
        ++on_axis;
        expect_vec3_near(mesh.normals[i], {0, p.y > 0 ? 1.0f : -1.0f, 0}, 1e-3f);
    }
    EXPECT_EQ(on_axis, 8 * 4);  // 4 patches each, 4 samples per row
}

TEST(TeapotTest, SeenFromOutsideNearlyAllOfItFacesTheViewer) {
    // Not all: through the gap around the lid, and into the spout, one sees the inside.
    EXPECT_GT(front_facing_fraction(make_teapot(16), 16), 0.98f);
}

}  // namespace
}  // namespace shadelab
