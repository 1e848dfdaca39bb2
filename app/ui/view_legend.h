// The key to the arrows' colours, at the bottom left of the 3D view while arrows are shown: a box
// with one line per vector and its meaning, or, in a small view (a thumbnail, a handout), a single
// row of swatches and letters so that it covers little.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"

namespace shadelab {

// Where the legend is, in framebuffer pixels (top-left origin); nothing when it is not shown.
std::optional<Rect> legend_rect(const LabState& state, const FrameInfo& info, const UiFonts& fonts);
void draw_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts);

}  // namespace shadelab
