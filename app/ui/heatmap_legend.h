// What the panel draws over the 3D view itself, in ImGui's background draw list: the heatmap's
// colour bar (heat_color from 0 to kHeatmapMaxDegrees, along the bottom of the view, clear of
// the arrow legend, with as many tick labels as fit) and the compare view's divider with its
// "correct" / "chosen" captions.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"

namespace shadelab {

// Where the colour bar's box is, in framebuffer pixels (top-left origin); nothing without the heatmap.
std::optional<Rect> heatmap_legend_rect(const LabState& state, const FrameInfo& info, const UiFonts& fonts);
void draw_heatmap_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts);

// Where the compare view's dividers (a line where two bands meet, with a grip between two halves)
// and its captions (what each band shows of the compared parameter) are, for the labels to keep off
// (framebuffer pixels); none without it.
std::vector<Rect> compare_divider_rects(const LabState& state, const FrameInfo& info, const UiFonts& fonts);
void draw_compare_dividers(const LabState& state, const FrameInfo& info, const UiFonts& fonts);

}  // namespace shadelab
