#include "core/lobe.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab {

float phong_lobe(float theta_degrees, float alpha) {
    return std::pow(std::max(0.0f, std::cos(glm::radians(theta_degrees))), alpha);
}

float blinn_lobe_in_plane(float theta_degrees, float alpha_blinn) {
    return std::pow(std::max(0.0f, std::cos(glm::radians(theta_degrees) * 0.5f)), alpha_blinn);
}

std::optional<float> blinn_lobe_across(float theta_degrees, float alpha_blinn, float angle_l_v_degrees) {
    const float cos_psi = std::cos(glm::radians(angle_l_v_degrees) * 0.5f);
    const float sin_half_theta = std::sin(glm::radians(theta_degrees) * 0.5f);
    if (cos_psi <= 0.0f || sin_half_theta > cos_psi) return std::nullopt;
    const float sin_phi = sin_half_theta / cos_psi;
    return std::pow(std::max(0.0f, 1.0f - sin_phi * sin_phi), 0.5f * alpha_blinn);
}

}  // namespace shadelab
