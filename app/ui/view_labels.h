// The labels in the 3D view: each arrow's letter beyond its tip, the markers' names, and the key
// numbers at the pick (n·l, and r·v or n·h, whichever S uses), placed by label_layout.h so that
// none overlaps another, leaves the view or covers a legend. Arrows that coincide on screen (seen
// end-on, or one along the other) share one label.
#pragma once
#include "ui/frame_info.h"
#include "ui/gizmos.h"
#include "ui/imgui_session.h"
#include "ui/label_layout.h"

namespace shadelab {

struct ViewLabel {
    std::vector<LabelPart> parts;  // a name's parts, on one line; or the numbers' lines
    Rect rect;                     // framebuffer pixels, top-left origin
    bool numbers = false;          // the box of numbers at the pick
};

// The room a label needs beside what it names, in pixels (half its width and its height, with
// the gap): for the framing, so that each label has a place inside the view.
glm::vec2 label_room(const Label& label, const FrameInfo& info, const UiFonts& fonts);

std::vector<ViewLabel> place_view_labels(const LabState& state, const FrameInfo& info, const Gizmos& gizmos,
                                         const UiFonts& fonts, const std::vector<Rect>& obstacles);
void draw_view_labels(const std::vector<ViewLabel>& labels, const FrameInfo& info, const UiFonts& fonts);

// What the layout records of them: their text and rectangles, and the arrows' tips.
ViewLayout view_layout(const std::vector<ViewLabel>& labels, std::vector<PlacedLabel> legends, const FrameInfo& info,
                       const Gizmos& gizmos);

}  // namespace shadelab
