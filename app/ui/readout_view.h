// The readout at the picked point, at the top of the panel: what happens there in plain words,
// n, l, v, r, h in the lighting space (coloured as their arrows), n·l, r·v, n·h and the angles,
// S with the ambient, diffuse and specular terms, and the CPU colour beside the GPU's pixel.
// In the compare view, first both halves side by side at the pick; the rest is the pick's half.
// Without a pick, a one-line hint.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"

namespace shadelab {

void draw_readout(const LabState& state, const FrameInfo& info, const UiFonts& fonts);

}  // namespace shadelab
