// The lighting vectors at the pick as 3D arrows with labels (l, r, h for the selected light), the
// lights' markers, the hedgehogs, and the legend. Built from the frame's readout; arrows are drawn
// in world space.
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

// Where a light is drawn: a point light at its position; a directional one as a sun kSunDistance
// out along its direction from the model's origin, with an arrow (in Gizmos::arrows) showing the
// way its light travels.
constexpr float kSunDistance = 2.4f;  // world units: outside the unit sphere and the arrows at a pick

struct LightMarker {
    glm::vec3 world;
    glm::vec3 color;
    std::string label;  // "light", or "light 2" among several
};

struct Gizmos {
    std::vector<Arrow> arrows;
    std::vector<Label> labels;
    std::vector<LineSegment> hedgehogs;
    std::vector<LightMarker> lights;  // every light that shines, while the arrows are shown at a pick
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
