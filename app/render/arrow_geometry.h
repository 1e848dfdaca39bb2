// The CPU side of the overlay arrows, without GL: the mesh of a unit arrow along +z and the
// matrix that places it in the world along any direction.
#pragma once
#include "core/mesh.h"

#include <glm/glm.hpp>
#include <optional>

namespace shadelab {

// Proportions of the unit arrow (length 1, from z = 0 to the tip at z = 1).
constexpr int kArrowSegments = 16;
constexpr float kArrowHeadLength = 0.25f;
constexpr float kArrowShaftRadius = 0.015f;
constexpr float kArrowHeadRadius = 0.055f;
// World units: thinner arrows are widened (head and shaft alike) so short ones stay visible.
constexpr float kArrowMinShaftRadius = 0.006f;

// A closed mesh, counter-clockwise from outside: the shaft (cylinder and tail cap) is the first
// shaft_triangles triangles, the head (cone and its base ring) the rest. The two parts are convex
// and lie either side of the plane z = 1 - kArrowHeadLength.
struct ArrowMesh {
    Mesh mesh;
    std::size_t shaft_triangles = 0;
};
ArrowMesh make_unit_arrow();

// A right-handed orthonormal basis whose third column is unit_direction (Duff et al. 2017:
// exact for every direction, ±z included).
glm::mat3 frame_along(glm::vec3 unit_direction);

// Maps the unit arrow to one from origin along normalize(direction) with the given length, its
// shaft at least min_shaft_radius (and kArrowMinShaftRadius) thick, or nothing for a zero,
// non-finite or non-positive direction or length.
std::optional<glm::mat4> arrow_model_matrix(glm::vec3 origin, glm::vec3 direction, float length,
                                            float min_shaft_radius = 0.0f);

}  // namespace shadelab
