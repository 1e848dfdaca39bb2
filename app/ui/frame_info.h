// What one frame of the lab computed, for the panels to show: the readout at the pick (with the
// colour the GPU drew there), warnings, and the mesh error (if an OBJ failed to load).
#pragma once
#include "core/picking.h"
#include "render/renderer.h"

#include <optional>
#include <string>
#include <vector>

namespace shadelab {

struct FrameInfo {
    Readout readout;                    // hit == false when nothing is picked; with the GPU's pixel there
    Readout world_readout;              // the same point lit in world space (how the arrows are drawn)
    std::vector<std::string> warnings;  // e.g. a singular model matrix
    std::string mesh_error;             // the last mesh that failed to load, and why
    Viewport view;                      // the 3D view in framebuffer pixels (GL coordinates)
    glm::ivec2 framebuffer_size{1};
    float pixels_per_point = 1.0f;  // framebuffer pixels per ImGui point (HiDPI)

    // A framebuffer y the other way up: GL counts from the bottom, ImGui and the mouse from the top.
    float flip_y(float y) const { return float(framebuffer_size.y) - y; }
    // The 3D view's top-left corner, in framebuffer pixels from the top-left.
    glm::vec2 view_top_left() const { return {float(view.origin.x), flip_y(float(view.origin.y + view.size.y))}; }
};

}  // namespace shadelab
