// The one lighting equation of ShadeLab (app/README.md), on the CPU. shaders/lighting.glsl is the
// same code in GLSL, term by term; tests/render/test_agreement.cpp proves they agree per pixel.
//
//   colour = sum over the lights i of  ka C Li + kd max(0, n.li) C Li + [n.li > 0] ks Si Li,
//            each channel clamped to [0,1] once, after the sum
//   Si = max(0, ri.v)^alpha  (Phong, ri = 2(n.li)n - li)   or   max(0, n.hi)^alpha'  (Blinn-Phong)
//
// The ambient term is per light, as each light of OpenGL's fixed-function pipeline carries its
// own ambient colour: with one light it is the ka C Lc of the slides, and a second light brightens
// the side the first leaves dark.
#pragma once
#include "core/lab_state.h"

#include <optional>

namespace shadelab {

struct LightingInputs {
    Lighting model = Lighting::Phong;
    float exponent = 32.0f;         // alpha for Phong, alpha' for Blinn-Phong
    bool normalize_halfway = true;  // false: the classic mistake h = (l + v) / 2
    glm::vec3 material_color{1.0f};
    float ka = 0.1f, kd = 0.7f, ks = 0.5f;
};

LightingInputs lighting_inputs(const LabState& state);

// alpha' in use: 4 alpha when blinn_match is on, else blinn_exponent.
float blinn_exponent(const LabState& state);

// One light's part of the equation.
struct LightingTerms {
    glm::vec3 r{0.0f};  // reflection of l about n
    glm::vec3 h{0.0f};  // halfway vector
    float n_dot_l = 0.0f, r_dot_v = 0.0f, n_dot_h = 0.0f;
    float specular_factor = 0.0f;  // S
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
    glm::vec3 sum() const { return ambient + diffuse + specular; }  // not clamped: the lights add first
};

// n, l, v: unit vectors pointing away from the surface (a zero vector stands for "undefined"
// and lights nothing but the ambient term, so no NaN can come out); light_color: Li.
LightingTerms evaluate_lighting(const LightingInputs& in, glm::vec3 light_color, glm::vec3 n, glm::vec3 l, glm::vec3 v);

// The colour the lights' sums give: each channel clamped to [0, 1].
glm::vec3 clamp_color(glm::vec3 sum);

// Unit vector, or (0,0,0) for a vector too short to have a direction.
glm::vec3 safe_normalize(glm::vec3 v);

// The angle between two directions in degrees (0 to 180), or nothing when either has no direction.
std::optional<float> angle_degrees(glm::vec3 a, glm::vec3 b);

}  // namespace shadelab
