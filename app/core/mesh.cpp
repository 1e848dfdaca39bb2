// The Mesh type's queries, area-weighted normals, fitting into the unit sphere, and the table of
// built-in meshes by name.
#include "core/mesh.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <utility>

namespace shadelab {

namespace {

// Twice the triangle's area, along its normal (counter-clockwise winding points it outwards).
glm::vec3 cross_of_edges(const Mesh& mesh, const glm::uvec3& t) {
    const glm::vec3& a = mesh.positions[t.x];
    return glm::cross(mesh.positions[t.y] - a, mesh.positions[t.z] - a);
}

struct BuiltinMesh {
    const char* name;
    Mesh (*make)(int tessellation);
};

constexpr std::array<BuiltinMesh, 5> kBuiltinMeshes = {{
    {"sphere", make_sphere},
    {"torus", make_torus},
    {"cube", make_cube},
    {"plane", make_plane},
    {"teapot", make_teapot},
}};

}  // namespace

glm::vec3 Mesh::face_normal(std::size_t triangle) const {
    const glm::vec3 c = cross_of_edges(*this, triangles[triangle]);
    const float length = glm::length(c);
    return length > 0.0f ? c / length : glm::vec3(0.0f);
}

float Mesh::bounding_radius() const {
    float radius = 0.0f;
    for (const glm::vec3& p : positions) radius = std::max(radius, glm::length(p));
    return radius;
}

void compute_area_weighted_normals(Mesh& mesh) {
    std::vector<glm::vec3> sums(mesh.positions.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 c = cross_of_edges(mesh, t);
        sums[t.x] += c;
        sums[t.y] += c;
        sums[t.z] += c;
    }
    for (glm::vec3& n : sums) {
        const float length = glm::length(n);
        n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    mesh.normals = std::move(sums);
}

// In double precision, so that any finite float coordinates fit without overflow.
void fit_unit_sphere(Mesh& mesh) {
    if (mesh.positions.empty()) return;
    glm::dvec3 lo = mesh.positions.front();
    glm::dvec3 hi = lo;
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double radius = 0.0;
    for (const glm::vec3& p : mesh.positions) {
        radius = std::max(radius, glm::length(glm::dvec3(p) - centre));
    }
    const double scale = radius > 0.0 ? 1.0 / radius : 1.0;
    for (glm::vec3& p : mesh.positions) p = glm::vec3((glm::dvec3(p) - centre) * scale);
}

const std::vector<std::string>& builtin_mesh_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> result;
        for (const BuiltinMesh& m : kBuiltinMeshes) result.emplace_back(m.name);
        return result;
    }();
    return names;
}

bool is_builtin_mesh(const std::string& name) {
    return std::any_of(kBuiltinMeshes.begin(), kBuiltinMeshes.end(),
                       [&](const BuiltinMesh& m) { return name == m.name; });
}

Mesh make_builtin_mesh(const std::string& name, int tessellation) {
    const auto it = std::find_if(kBuiltinMeshes.begin(), kBuiltinMeshes.end(),
                                 [&](const BuiltinMesh& m) { return name == m.name; });
    assert(it != kBuiltinMeshes.end() && "make_builtin_mesh: not a built-in mesh name");
    return it != kBuiltinMeshes.end() ? it->make(tessellation) : Mesh{};
}

}  // namespace shadelab
