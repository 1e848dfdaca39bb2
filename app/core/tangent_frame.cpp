// Tangent frames: T, the handedness s and B = s n x T at each vertex, from a parametrisation's
// derivatives (the built-in shapes) or from the texture coordinates of the triangles (OBJ files).
#include "core/mesh.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

glm::vec3 Mesh::bitangent(std::size_t vertex) const {
    return tangents[vertex].w * glm::cross(normals[vertex], glm::vec3(tangents[vertex]));
}

glm::vec4 tangent_frame(glm::vec3 n, glm::vec3 dp_du, glm::vec3 dp_dv) {
    const float scale = std::max(glm::length(dp_du), glm::length(dp_dv));
    const auto usable = [&](glm::vec3 d) { return scale > 0.0f && glm::length(d) > 1e-4f * scale; };
    glm::vec3 t = dp_du - glm::dot(dp_du, n) * n;
    // Without a u direction, T from the v direction: B = n x T gives T = B x n for T, B
    // perpendicular to n.
    if (!usable(t)) t = glm::cross(dp_dv - glm::dot(dp_dv, n) * n, n);
    if (!usable(t)) {
        const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        return {glm::normalize(glm::cross(axis, n)), 1.0f};
    }
    t = glm::normalize(t);
    return {t, glm::dot(glm::cross(n, t), dp_dv) < 0.0f ? -1.0f : 1.0f};
}

// In double precision, so that any finite coordinates give finite sums.
void compute_uv_tangents(Mesh& mesh) {
    std::vector<glm::dvec3> along_u(mesh.positions.size(), glm::dvec3(0.0));
    std::vector<glm::dvec3> along_v(mesh.positions.size(), glm::dvec3(0.0));
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 p0(mesh.positions[t.x]);
        const glm::dvec3 e1 = glm::dvec3(mesh.positions[t.y]) - p0, e2 = glm::dvec3(mesh.positions[t.z]) - p0;
        const glm::dvec2 w0(mesh.texcoords[t.x]);
        const glm::dvec2 w1 = glm::dvec2(mesh.texcoords[t.y]) - w0, w2 = glm::dvec2(mesh.texcoords[t.z]) - w0;
        // e1 = w1.x dp/du + w1.y dp/dv, and e2 likewise: solved for dp/du and dp/dv by Cramer's rule,
        // det = w1.x w2.y - w2.x w1.y, then weighted by the triangle's area (twice it: |e1 x e2|).
        const double det = w1.x * w2.y - w2.x * w1.y;
        if (!(std::abs(det) > 0.0)) continue;
        const double weight = glm::length(glm::cross(e1, e2)) / det;
        const glm::dvec3 du = (w2.y * e1 - w1.y * e2) * weight;
        const glm::dvec3 dv = (w1.x * e2 - w2.x * e1) * weight;
        if (!std::isfinite(glm::dot(du, du) + glm::dot(dv, dv))) continue;
        for (int i = 0; i < 3; ++i) {
            along_u[t[i]] += du;
            along_v[t[i]] += dv;
        }
    }
    mesh.tangents.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const double size = std::max(glm::length(along_u[i]), glm::length(along_v[i]));
        const double to_unit = size > 0.0 && std::isfinite(size) ? 1.0 / size : 0.0;
        mesh.tangents[i] = tangent_frame(mesh.normals[i], glm::vec3(along_u[i] * to_unit),
                                         glm::vec3(along_v[i] * to_unit));
    }
}

}  // namespace shadelab
