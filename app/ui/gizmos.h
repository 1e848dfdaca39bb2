// The lighting vectors at the pick as 3D arrows with labels, the light marker, the hedgehogs,
// and the legend. Built from the frame's readout; arrows are drawn in world space.
#pragma once
#include "core/mesh.h"
#include "render/overlay_renderer.h"
#include "ui/frame_info.h"
#include "ui/imgui_session.h"

#include <array>

namespace shadelab {

struct VectorStyle {
    const char* label;    // "n"
    const char* meaning;  // "surface normal"
    glm::vec3 color;      // linear RGB
};

// n, l, v, r, h in that order, and the correct normal drawn beside a wrong one.
const std::array<VectorStyle, 5>& vector_styles();
const VectorStyle& correct_normal_style();

struct Label {
    glm::vec3 world;  // where (an arrow's tip)
    std::string text;
    glm::vec3 color;
};

struct Gizmos {
    std::vector<Arrow> arrows;
    std::vector<Label> labels;
    std::vector<LineSegment> hedgehogs;
};

Gizmos build_gizmos(const LabState& state, const FrameInfo& info, const Mesh& mesh);

// Draws the overlays of a frame: hedgehogs, arrows, light marker (GL), then labels (ImGui).
void draw_overlay_geometry(const LabState& state, const FrameInfo& info, const Gizmos& gizmos,
                           OverlayRenderer& overlays);
void draw_labels(const LabState& state, const FrameInfo& info, const Gizmos& gizmos, const UiFonts& fonts);
void draw_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts);

// Framebuffer pixel (top-left origin) of a world point, or nullopt behind the eye.
std::optional<glm::vec2> project_to_pixel(const LabState& state, const FrameInfo& info, glm::vec3 world);

}  // namespace shadelab
