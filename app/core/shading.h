// The CPU reference of the three shading models at a point of a triangle, computed the way the
// shaders do it: the vertex stage maps each corner into the lighting space, the rasteriser
// interpolates with the (perspective-correct) barycentrics, the fragment stage lights.
//   flat:    one colour per triangle: lit at its centroid with its face normal
//   gouraud: lit at each corner with the vertex normal, colours clamped, then interpolated
//   phong:   position and normal interpolated, normal renormalised, lit at the point
//            (with mistake.no_renormalize: the transformed normals interpolated and used as they
//            are, so a scale in the normal matrix and the interpolation both change their length);
//            with a normal map (core/normal_map.h), n = T m.x + B m.y + N m.z, T, B, N taken into the
//            space by the normal matrix and interpolated, m the map's normal at the point's (u, v);
//            in tangent space, l and v moved into each corner's frame (eye_tangent_frame),
//            interpolated and made unit, and n = m (or (0,0,1) without a map)
#pragma once
#include "core/lighting.h"
#include "core/mesh.h"
#include "core/spaces.h"

#include <vector>

namespace shadelab {

// One light at a point: its l, and its part of the equation there with n and v.
struct LightSample {
    glm::vec3 l{0.0f};
    LightingTerms terms;
};

struct SurfaceSample {
    glm::vec3 position{0.0f};  // in the lighting space, where the vectors below were evaluated
    glm::vec3 n{0.0f}, v{0.0f};
    std::vector<LightSample> lights;  // one per light of the frame, in order
    glm::vec3 lit_color{0.0f};        // the equation at that point: the lights' sums, clamped
    glm::vec3 color{0.0f};            // what the shading model draws there (for Gouraud: interpolated)
};

SurfaceSample shade_surface(const LabState& state, const LightingFrame& frame, const Mesh& mesh, std::size_t triangle,
                            glm::vec3 barycentric);

// The point of a triangle at barycentric coordinates, in object coordinates.
glm::vec3 surface_point(const Mesh& mesh, std::size_t triangle, glm::vec3 barycentric);

// A vertex's frame [T B N] in eye space (the frame of space=tangent): N by the normal matrix, T by
// VM and made perpendicular to N (Gram-Schmidt), B = s N x T. Precondition: mesh.has_tangent_frame().
glm::mat3 eye_tangent_frame(const LightingFrame& frame, const Mesh& mesh, std::size_t vertex);

// The light and view vectors at a point of the space (v from the frame's viewer model).
glm::vec3 light_vector(const FrameLight& light, glm::vec3 position);
glm::vec3 view_vector(const LightingFrame& frame, glm::vec3 position);

}  // namespace shadelab
