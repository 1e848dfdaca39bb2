// The unit arrow: a 16-sided cylinder with a tail cap, and a cone whose base ring meets the
// shaft's top ring exactly (shared positions, so no gap).
#include "render/arrow_geometry.h"

#include <cmath>
#include <glm/gtc/constants.hpp>

namespace shadelab {

namespace {

constexpr float kHeadBase = 1.0f - kArrowHeadLength;

glm::vec2 around(float j) {  // the unit circle at segment j (fractions give mid-angles)
    const float angle = glm::two_pi<float>() * j / float(kArrowSegments);
    return {std::cos(angle), std::sin(angle)};
}

// Adds a ring of kArrowSegments vertices; normal_of gets the ring direction.
template <class Normal>
unsigned add_ring(Mesh& mesh, float radius, float z, Normal normal_of) {
    const auto first = unsigned(mesh.positions.size());
    for (int j = 0; j < kArrowSegments; ++j) {
        const glm::vec2 c = around(float(j));
        mesh.positions.emplace_back(radius * c, z);
        mesh.normals.push_back(normal_of(c));
    }
    return first;
}

unsigned next(unsigned ring, unsigned j) { return ring + (j + 1) % unsigned(kArrowSegments); }

// The quads joining ring `from` to ring `to`, facing tangent x (to - from): bottom to top faces
// outwards, inner to outer faces -z.
void add_band(Mesh& mesh, unsigned from, unsigned to) {
    for (unsigned j = 0; j < unsigned(kArrowSegments); ++j) {
        mesh.triangles.emplace_back(from + j, next(from, j), next(to, j));
        mesh.triangles.emplace_back(from + j, next(to, j), to + j);
    }
}

}  // namespace

ArrowMesh make_unit_arrow() {
    ArrowMesh arrow;
    Mesh& m = arrow.mesh;
    const auto radial = [](glm::vec2 c) { return glm::vec3(c, 0.0f); };
    const auto back = [](glm::vec2) { return glm::vec3(0.0f, 0.0f, -1.0f); };

    // Shaft: the side, then the tail cap as a fan facing -z.
    add_band(m, add_ring(m, kArrowShaftRadius, 0.0f, radial), add_ring(m, kArrowShaftRadius, kHeadBase, radial));
    const unsigned tail = add_ring(m, kArrowShaftRadius, 0.0f, back);
    const auto tail_centre = unsigned(m.positions.size());
    m.positions.emplace_back(0.0f);
    m.normals.push_back(back({}));
    for (unsigned j = 0; j < unsigned(kArrowSegments); ++j)
        m.triangles.emplace_back(tail_centre, next(tail, j), tail + j);
    arrow.shaft_triangles = m.triangles.size();

    // Head: the base ring facing -z from the shaft out to the head radius, then the cone with
    // smooth normals perpendicular to its slant. Its bands shrink towards the tip, so only a tiny
    // last fan (one tip vertex per segment, with the mid-angle normal) shows any faceting.
    add_band(m, add_ring(m, kArrowShaftRadius, kHeadBase, back), add_ring(m, kArrowHeadRadius, kHeadBase, back));
    const auto slant = [](glm::vec2 c) { return glm::normalize(glm::vec3(kArrowHeadLength * c, kArrowHeadRadius)); };
    unsigned ring = add_ring(m, kArrowHeadRadius, kHeadBase, slant);
    for (const float fraction : {0.5f, 0.25f, 0.125f}) {  // of the head's radius still to go
        const unsigned inner = add_ring(m, fraction * kArrowHeadRadius, 1.0f - fraction * kArrowHeadLength, slant);
        add_band(m, ring, inner);
        ring = inner;
    }
    for (unsigned j = 0; j < unsigned(kArrowSegments); ++j) {
        m.positions.emplace_back(0.0f, 0.0f, 1.0f);
        m.normals.push_back(slant(around(float(j) + 0.5f)));
        m.triangles.emplace_back(ring + j, next(ring, j), unsigned(m.positions.size() - 1));
    }
    return arrow;
}

glm::mat3 frame_along(glm::vec3 n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return {glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x), glm::vec3(b, sign + n.y * n.y * a, -n.y), n};
}

std::optional<glm::mat4> arrow_model_matrix(glm::vec3 origin, glm::vec3 direction, float length,
                                            float min_shaft_radius) {
    const float norm = glm::length(direction);
    if (!(norm > 1e-12f) || !std::isfinite(norm) || !(length > 0.0f) || !std::isfinite(length)) return std::nullopt;
    const float thinnest = std::isfinite(min_shaft_radius) ? std::max(kArrowMinShaftRadius, min_shaft_radius)
                                                           : kArrowMinShaftRadius;
    const float width = std::max(length, thinnest / kArrowShaftRadius);  // scales x and y
    const glm::mat3 frame = frame_along(direction / norm);
    return glm::mat4(glm::vec4(frame[0] * width, 0.0f), glm::vec4(frame[1] * width, 0.0f),
                     glm::vec4(frame[2] * length, 0.0f), glm::vec4(origin, 1.0f));
}

}  // namespace shadelab
