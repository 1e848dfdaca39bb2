// What one frame of the lab computed, for the panels to show: the readout at the pick (with the
// colour the GPU drew there), warnings, the mesh error (if an OBJ failed to load), and how the
// view was framed and labelled.
#pragma once
#include "core/compare.h"
#include "core/picking.h"
#include "core/rect.h"
#include "lessons/check_keys.h"
#include "render/renderer.h"

#include <optional>
#include <string>
#include <vector>

namespace shadelab {

// A label drawn in the view, where it went (framebuffer pixels, top-left origin).
struct PlacedLabel {
    std::string text;  // all its parts: "n", or "n = h" for arrows that coincide
    Rect rect;
};

// What the view shows where, in framebuffer pixels from the top-left: for the tests that check
// that nothing is hidden or covered.
struct ViewLayout {
    std::vector<glm::vec2> tips;       // each arrow's tip
    std::vector<PlacedLabel> labels;   // the arrows', the markers', and the numbers at the pick
    std::vector<PlacedLabel> legends;  // the arrow legend and the heatmap's colour bar, as boxes
};

struct FrameInfo {
    Readout readout;        // hit == false when nothing is picked; with the GPU's pixel there
    Readout world_readout;  // the same point lit in world space (how the arrows are drawn)
    // The compare view (core/compare.h): the band the pick is in, whose state readout, world_readout
    // and the arrows show, and each band's readout at the same point (empty without it; the pick's
    // own band's without the GPU pixel, which readout has).
    int pick_band = 0;
    std::vector<Readout> band_readouts;
    std::vector<std::string> warnings;  // e.g. a singular model matrix
    std::string mesh_error;             // the last mesh that failed to load, and why
    Viewport view;                      // the 3D view in framebuffer pixels (GL coordinates)
    Camera viewer;                      // what the view is drawn from: the state's camera (or its observer), framed
    glm::ivec2 framebuffer_size{1};
    float pixels_per_point = 1.0f;  // framebuffer pixels per ImGui point (HiDPI)
    float view_scale = 1.0f;        // framebuffer pixels per design point: the UI scale times pixels_per_point
    ViewLayout layout;
    // T and B exist (the mesh has texture coordinates): show.tangent_frame draws them.
    bool mesh_has_tangent_frame = false;

    // What a lesson's checks and a script's expectations read.
    PickReadouts readouts() const { return {readout, pick_band, band_readouts}; }

    // A framebuffer y the other way up: GL counts from the bottom, ImGui and the mouse from the top.
    float flip_y(float y) const { return float(framebuffer_size.y) - y; }
    // The 3D view's top-left corner, in framebuffer pixels from the top-left.
    glm::vec2 view_top_left() const { return {float(view.origin.x), flip_y(float(view.origin.y + view.size.y))}; }
    // The 3D view in framebuffer pixels from the top-left.
    Rect view_rect() const { return {view_top_left(), view_top_left() + glm::vec2(view.size)}; }
};

}  // namespace shadelab
