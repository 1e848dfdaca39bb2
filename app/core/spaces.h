// The lighting spaces (app/README.md): everything the lighting needs - how points and
// normals get into the space, where the eye and the light are there, and the infinite-viewer v.
// The shaders receive exactly these values as uniforms, and the CPU reference uses them too.
//
//   object: p_m,                 n_m,               e_m = (VM)^-1 [0,0,0,1],  L_m = M^-1 L_w
//   world:  p_w = M p_m,         n_w = M^-T n_m,    e_w = V^-1 [0,0,0,1],     L_w
//   eye:    p_e = VM p_m,        n_e = (VM)^-T n_m, e_e = 0,                  L_e = V L_w
//   clip:   p_c = PVM p_m / w,   n_c = A^-T n_m,        e_c at infinity,          L_c = P V L_w / w
//           with A = mat3(PVM), the linear part: a projective map has no single 3x3 normal matrix
//
// Clip space is "don't do it": it applies the same formulas after the projection, which is not a
// similarity (not even affine), so angles (and the picture) come out distorted. Its eye lies at
// infinity along -z (normalised device coordinates look down +z), so both viewer models give
// v = (0,0,-1) there. A point with w <= 0 (on or behind the eye plane) has no proper image: the
// division mirrors one behind the eye, and w is kept at +-1e-6 so one on the plane stays finite.
#pragma once
#include "core/lab_state.h"

#include <string>
#include <vector>

namespace shadelab {

struct LightingFrame {
    Space space = Space::Eye;              // the space actually used (see warnings)
    glm::mat4 point_to_space{1.0f};        // object coordinates -> space (homogeneous)
    bool divide_by_w = false;              // clip: points are p / w after point_to_space
    glm::mat3 normal_to_space{1.0f};       // per state.normal_transform
    bool local_viewer = true;              // false: v = view_dir everywhere
    glm::vec3 eye{0.0f};                   // eye position in the space (local viewer)
    glm::vec3 view_dir{0.0f, 0.0f, 1.0f};  // v of the infinite viewer: -look, in the space (unit)
    glm::vec3 light{0.0f};                 // light position in the space
    std::vector<std::string> warnings;     // e.g. a singular M, and what was done instead
};

glm::vec3 light_world_position(const LabState& state);  // light.position taken from its frame

LightingFrame make_lighting_frame(const LabState& state, float aspect);

// A point of the mesh (object coordinates) taken into the frame's space.
glm::vec3 to_space(const LightingFrame& frame, glm::vec3 object_point);

const char* space_name(Space space);

}  // namespace shadelab
