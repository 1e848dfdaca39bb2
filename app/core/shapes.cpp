// The procedural shapes: UV sphere, torus, cube and plane, each with exact normals, texture
// coordinates and tangent frames from its parametrisation, and counter-clockwise outward winding.
#include "core/mesh.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

// The index of a new vertex at p with normal n, texture coordinates uv and the tangent frame of
// a surface that moves along dp_du as u grows and along dp_dv as v grows.
unsigned add_vertex(Mesh& mesh, const glm::vec3& p, const glm::vec3& n, glm::vec2 uv, glm::vec3 dp_du,
                    glm::vec3 dp_dv) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(n);
    mesh.texcoords.push_back(uv);
    mesh.tangents.push_back(tangent_frame(n, dp_du, dp_dv));
    return static_cast<unsigned>(mesh.positions.size() - 1);
}

// Two triangles for the quad a b c d, counter-clockwise seen from the front.
void add_quad(Mesh& mesh, unsigned a, unsigned b, unsigned c, unsigned d) {
    mesh.triangles.emplace_back(a, b, c);
    mesh.triangles.emplace_back(a, c, d);
}

// A flat n x n grid spanning centre +- u +- v, facing cross(u, v) (u, v orthogonal, unit), with
// texture coordinates from 0 to 1 along u and along v.
void add_grid(Mesh& mesh, const glm::vec3& centre, const glm::vec3& u, const glm::vec3& v, int n) {
    const glm::vec3 normal = glm::cross(u, v);
    const auto first = static_cast<unsigned>(mesh.positions.size());
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            const float s = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(n);
            const float t = -1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(n);
            add_vertex(mesh, centre + s * u + t * v, normal, {0.5f * (s + 1.0f), 0.5f * (t + 1.0f)}, u, v);
        }
    }
    const auto row = static_cast<unsigned>(n + 1);
    for (unsigned j = 0; j < static_cast<unsigned>(n); ++j) {
        for (unsigned i = 0; i < static_cast<unsigned>(n); ++i) {
            const unsigned a = first + j * row + i;
            add_quad(mesh, a, a + 1, a + row + 1, a + row);
        }
    }
}

int grid_size(int tessellation) { return std::max(1, tessellation / 8); }

// The fraction k/n of a full turn, in radians.
float turn(int k, int n) { return glm::two_pi<float>() * static_cast<float>(k) / static_cast<float>(n); }

}  // namespace

// Seen from outside, the azimuth phi grows to the right (from +z towards +x) and the polar angle
// theta downwards, so the quad (theta_i, phi_j), (theta_i+1, phi_j), (theta_i+1, phi_j+1),
// (theta_i, phi_j+1) runs counter-clockwise. u = phi / 2 pi grows along dp/dphi, which points
// along (cos phi, 0, -sin phi); v = 1 - theta / pi grows along -dp/dtheta.
Mesh make_sphere(int tessellation) {
    const int segments = std::max(3, tessellation);
    const int rings = std::max(2, tessellation / 2);
    const auto s = static_cast<unsigned>(segments);
    Mesh mesh;
    // Vertex j of ring i (1 .. rings-1, j from 0 to s), at its place with the others' u.
    const auto add_ring_vertex = [&](int i, int j) {
        const float theta = 0.5f * turn(i, rings), phi = turn(j % segments, segments);
        const glm::vec3 p(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
        const glm::vec3 minus_dp_dtheta(-std::cos(theta) * std::sin(phi), std::sin(theta),
                                        -std::cos(theta) * std::cos(phi));
        const glm::vec2 uv(float(j) / float(segments), 1.0f - float(i) / float(rings));
        add_vertex(mesh, p, p, uv, {std::cos(phi), 0.0f, -std::sin(phi)}, minus_dp_dtheta);
    };
    // A pole's vertex for the triangle of segment j, with the frame of the meridian in the middle of
    // the segment: the limit of the ring's frames there as theta goes to 0 or pi.
    const auto add_pole_vertex = [&](float y, unsigned j) {
        const float phi = 0.5f * (turn(int(j), segments) + turn(int(j) + 1, segments));
        const glm::vec3 p(0.0f, y, 0.0f);
        const glm::vec2 uv((float(j) + 0.5f) / float(segments), 0.5f * (y + 1.0f));
        add_vertex(mesh, p, p, uv, {std::cos(phi), 0.0f, -std::sin(phi)},
                   -y * glm::vec3(std::sin(phi), 0, std::cos(phi)));
    };
    for (unsigned j = 0; j < s; ++j) add_pole_vertex(1.0f, j);
    for (int i = 1; i < rings; ++i) {
        for (int j = 0; j <= segments; ++j) add_ring_vertex(i, j);
    }
    const auto south = static_cast<unsigned>(mesh.positions.size());
    for (unsigned j = 0; j < s; ++j) add_pole_vertex(-1.0f, j);
    const auto ring_vertex = [&](int ring, unsigned j) {  // ring 1 .. rings-1, j 0 .. s
        return s + static_cast<unsigned>(ring - 1) * (s + 1) + j;
    };
    for (unsigned j = 0; j < s; ++j) {
        mesh.triangles.emplace_back(j, ring_vertex(1, j), ring_vertex(1, j + 1));
        for (int i = 1; i + 1 < rings; ++i) {
            add_quad(mesh, ring_vertex(i, j), ring_vertex(i + 1, j), ring_vertex(i + 1, j + 1), ring_vertex(i, j + 1));
        }
        mesh.triangles.emplace_back(south + j, ring_vertex(rings - 1, j + 1), ring_vertex(rings - 1, j));
    }
    return mesh;
}

// u goes around the y axis (from +z towards +x), v around the tube (from outwards towards +y):
// seen from outside at u = v = 0, u grows to the right and v upwards. The last row and column of
// vertices lie where the first do, with u = 1 or v = 1.
Mesh make_torus(int tessellation) {
    constexpr float kMajor = 0.7f;
    constexpr float kMinor = 0.3f;
    const int segments = std::max(3, tessellation);
    const int sides = std::max(3, tessellation / 2);
    Mesh mesh;
    for (int i = 0; i <= segments; ++i) {
        const float alpha = turn(i % segments, segments);
        const glm::vec3 out(std::sin(alpha), 0.0f, std::cos(alpha));
        const glm::vec3 around(std::cos(alpha), 0.0f, -std::sin(alpha));
        for (int j = 0; j <= sides; ++j) {
            const float beta = turn(j % sides, sides);
            const glm::vec3 n = std::cos(beta) * out + std::sin(beta) * glm::vec3(0, 1, 0);
            const glm::vec3 up_the_tube = -std::sin(beta) * out + std::cos(beta) * glm::vec3(0, 1, 0);
            const glm::vec2 uv(float(i) / float(segments), float(j) / float(sides));
            add_vertex(mesh, kMajor * out + kMinor * n, n, uv, around, up_the_tube);
        }
    }
    const auto s = static_cast<unsigned>(segments);
    const auto t = static_cast<unsigned>(sides);
    const auto index = [&](unsigned i, unsigned j) { return i * (t + 1) + j; };
    for (unsigned i = 0; i < s; ++i) {
        for (unsigned j = 0; j < t; ++j) {
            add_quad(mesh, index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
        }
    }
    return mesh;
}

// Half the side: a side of 2 would reach sqrt(3) from the centre and overfill the first view.
constexpr float kCubeHalfSide = 0.6f;

Mesh make_cube(int tessellation) {
    const int n = grid_size(tessellation);
    Mesh mesh;
    // For each face: its outward normal, then u and v with cross(u, v) = normal.
    const glm::vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const auto& face : faces) add_grid(mesh, face[0], face[1], face[2], n);
    for (glm::vec3& p : mesh.positions) p *= kCubeHalfSide;
    return mesh;
}

Mesh make_plane(int tessellation) {
    Mesh mesh;
    add_grid(mesh, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, grid_size(tessellation));
    return mesh;
}

}  // namespace shadelab
