// The heatmap's colour scale (viridis, sampled at five stops and interpolated linearly): dark
// blue for 0, yellow for 1. shaders/surface.frag holds the same stops.
#pragma once
#include <glm/glm.hpp>

namespace shadelab {

glm::vec3 heat_color(float t);  // t clamped to [0,1]

// The angle the heatmap's full scale stands for.
constexpr float kHeatmapMaxDegrees = 90.0f;

}  // namespace shadelab
