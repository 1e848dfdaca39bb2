// The specular lobe plot of the panel: the specular factor S against the angle θ between r and
// v, for Phong, cos^α(θ), and for Blinn-Phong, cos^α'(θ/2) (in the plane of incidence the angle
// between n and h is half the angle between r and v, which is why α' ≈ 4α gives the same lobe),
// with the picked point marked on both curves. Drawn with ImDrawList, the full panel width.
#pragma once
#include "core/picking.h"

namespace shadelab {

void draw_lobe_plot(const LabState& state, const Readout& readout);

}  // namespace shadelab
