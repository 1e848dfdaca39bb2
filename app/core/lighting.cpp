#include "core/lighting.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

glm::vec3 safe_normalize(glm::vec3 v) {
    const float length = glm::length(v);
    return length > 1e-12f ? v / length : glm::vec3(0.0f);
}

std::optional<float> angle_degrees(glm::vec3 a, glm::vec3 b) {
    const glm::vec3 ua = safe_normalize(a), ub = safe_normalize(b);
    if (ua == glm::vec3(0.0f) || ub == glm::vec3(0.0f)) return std::nullopt;
    return glm::degrees(std::acos(std::clamp(glm::dot(ua, ub), -1.0f, 1.0f)));
}

float blinn_exponent(const LabState& state) { return state.blinn_match ? 4.0f * state.exponent : state.blinn_exponent; }

LightingInputs lighting_inputs(const LabState& state) {
    LightingInputs in;
    in.model = state.lighting;
    in.exponent = state.lighting == Lighting::Phong ? state.exponent : blinn_exponent(state);
    in.normalize_halfway = !state.mistake.unnormalized_halfway;
    in.material_color = state.material.color;
    in.ka = state.material.ka;
    in.kd = state.material.kd;
    in.ks = state.material.ks;
    return in;
}

LightingTerms evaluate_lighting(const LightingInputs& in, glm::vec3 light_color, glm::vec3 n, glm::vec3 l,
                                glm::vec3 v) {
    LightingTerms t;
    t.n_dot_l = glm::dot(n, l);
    t.r = 2.0f * t.n_dot_l * n - l;
    t.h = in.normalize_halfway ? safe_normalize(l + v) : 0.5f * (l + v);
    t.r_dot_v = glm::dot(t.r, v);
    t.n_dot_h = glm::dot(n, t.h);

    const float base = in.model == Lighting::Phong ? t.r_dot_v : t.n_dot_h;
    t.specular_factor = std::pow(std::max(0.0f, base), in.exponent);

    const glm::vec3 lit = in.material_color * light_color;
    t.ambient = in.ka * lit;
    t.diffuse = in.kd * std::max(0.0f, t.n_dot_l) * lit;
    t.specular = t.n_dot_l > 0.0f ? in.ks * t.specular_factor * light_color : glm::vec3(0.0f);
    return t;
}

glm::vec3 clamp_color(glm::vec3 sum) { return glm::clamp(sum, 0.0f, 1.0f); }

}  // namespace shadelab
