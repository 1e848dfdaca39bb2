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
// Each light L is a homogeneous point: (position, 1) for a point light, (direction, 0) for a
// directional one, so the same 4x4 matrices take both into the space (a direction ignores the
// translation). In clip space the division by w makes a directional light a point: the vanishing
// point of its direction, since a projective map takes points at infinity to finite ones.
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

struct FrameLight {
    glm::vec4 position{0.0f, 0.0f, 0.0f, 1.0f};  // in the space: w = 1 a point, w = 0 a direction towards it
    glm::vec3 color{1.0f};
};

struct LightingFrame {
    Space space = Space::Eye;              // the space actually used (see warnings)
    glm::mat4 point_to_space{1.0f};        // object coordinates -> space (homogeneous)
    bool divide_by_w = false;              // clip: points are p / w after point_to_space
    glm::mat3 normal_to_space{1.0f};       // per state.normal_transform
    bool local_viewer = true;              // false: v = view_dir everywhere
    glm::vec3 eye{0.0f};                   // eye position in the space (local viewer)
    glm::vec3 view_dir{0.0f, 0.0f, 1.0f};  // v of the infinite viewer: -look, in the space (unit)
    std::vector<FrameLight> lights;        // the lights that shine (state.light_count), in order
    std::vector<std::string> warnings;     // e.g. a singular M, and what was done instead
};

// Light i (from 0) in world coordinates, taken from the frame it is attached to: (position, 1)
// for a point light, (direction, 0) for a directional one.
glm::vec4 light_in_world(const LabState& state, int index);

// The selected light, from 0 (state.selected_light counts from 1).
int selected_light_index(const LabState& state);

LightingFrame make_lighting_frame(const LabState& state, float aspect);

// A point of the mesh (object coordinates) taken into the frame's space.
glm::vec3 to_space(const LightingFrame& frame, glm::vec3 object_point);

const char* space_name(Space space);

}  // namespace shadelab
