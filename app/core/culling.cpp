#include "core/culling.h"

#include "core/transforms.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

namespace shadelab {

// For each vertex, the first vertex at the same place: the surface has one point there, however
// many vertices its texture coordinates or hard edges give it.
static std::vector<std::uint32_t> welded_vertices(const Mesh& mesh) {
    std::map<std::tuple<float, float, float>, std::uint32_t> first_at;
    std::vector<std::uint32_t> welded(mesh.positions.size());
    for (std::size_t i = 0; i < welded.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        welded[i] = first_at.try_emplace({p.x, p.y, p.z}, std::uint32_t(i)).first->second;
    }
    return welded;
}

bool is_closed_outward(const Mesh& mesh) {
    if (mesh.triangles.empty()) return false;
    const std::vector<std::uint32_t> welded = welded_vertices(mesh);
    const auto edge = [&](std::uint32_t from, std::uint32_t to) {
        return std::uint64_t(welded[from]) << 32 | welded[to];
    };
    std::vector<std::uint64_t> edges, reversed;
    edges.reserve(mesh.triangles.size() * 3);
    reversed.reserve(mesh.triangles.size() * 3);
    double six_volume = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            edges.push_back(edge(t[i], t[(i + 1) % 3]));
            reversed.push_back(edge(t[(i + 1) % 3], t[i]));
        }
        const glm::vec3 &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
        six_volume += double(glm::dot(a, glm::cross(b, c)));
    }
    std::sort(edges.begin(), edges.end());
    std::sort(reversed.begin(), reversed.end());
    // Each directed edge once, and the same set reversed: every edge has exactly one opposite.
    return std::adjacent_find(edges.begin(), edges.end()) == edges.end() && edges == reversed && six_volume > 0.0;
}

bool back_faces_hidden(float bounding_radius, const LabState& state, const Camera& viewer, float aspect) {
    if (is_singular(glm::mat3(model_matrix(state)))) return false;
    const glm::vec3 stretch = glm::abs(state.scale);
    const float world_radius = bounding_radius * std::max({stretch.x, stretch.y, stretch.z});
    const float t = std::tan(0.5f * glm::radians(viewer.fov));
    const float a = std::max(aspect, 1.0f / aspect);
    const float near_corner = viewer.near * std::sqrt(1.0f + t * t + a * a * t * t);
    const float distance = glm::length(viewer.eye - state.translate);
    return std::isfinite(distance) && std::isfinite(world_radius) && distance > world_radius + near_corner;
}

}  // namespace shadelab
