// What the panel draws over the 3D view itself, in ImGui's background draw list: the heatmap's
// colour bar (heat_color from 0 to kHeatmapMaxDegrees, along the bottom of the view, clear of
// the arrow legend) and the split view's divider with its "correct" / "chosen" captions.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"

namespace shadelab {

void draw_heatmap_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts);
void draw_split_divider(const LabState& state, const FrameInfo& info, const UiFonts& fonts);

}  // namespace shadelab
