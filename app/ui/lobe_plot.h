// The specular lobe plot of the panel: the specular factor S against θ = ∠(r, v) (core/lobe.h):
// Phong's cos^α θ; Blinn-Phong's cos^α′(θ/2), exact where n lies in the plane of l and v (which is
// why α′ ≈ 4α matches there); and, with a pick, Blinn-Phong across that plane for the pick's
// ∠(l, v), where the two lobes part. The pick's θ is marked with the S each model gives there.
// Drawn with ImDrawList, the full panel width.
#pragma once
#include "core/picking.h"

namespace shadelab {

void draw_lobe_plot(const LabState& state, const Readout& readout);

}  // namespace shadelab
