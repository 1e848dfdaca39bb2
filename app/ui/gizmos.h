// The lighting vectors at the pick as 3D arrows (l, r, h for the selected light), the markers
// (every light, the observed eye), the hedgehogs, and what names them. Built from the frame's
// readout; arrows are drawn in world space. Where their labels go is view_labels.h; the key to
// their colours is view_legend.h.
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
    glm::vec3 color;      // linear RGB, the current theme's (theme.h)
};

// n, l, v, r, h in that order, and the correct normal drawn beside a wrong one.
const std::array<VectorStyle, 5>& vector_styles();
const VectorStyle& correct_normal_style();
// T and B of the tangent frame (show.tangent_frame); its N is drawn in n's colour.
const std::array<VectorStyle, 2>& tangent_styles();

// The tangent frame at a hit in world coordinates: T and N interpolated from the corners (T, s)
// and n, T carried by M (it lies along the surface), N by M^-T, then T made perpendicular to N and
// B = s N x T, all unit. Nothing where the mesh has no texture coordinates.
struct TangentFrame {
    glm::vec3 t{1, 0, 0}, b{0, 1, 0}, n{0, 0, 1};
};
std::optional<TangentFrame> world_tangent_frame(const LabState& state, const Mesh& mesh, const PickHit& at);

struct Label {
    glm::vec3 world;  // what it names: an arrow's tip, a marker (the label goes beside it)
    glm::vec3 from;   // where that arrow starts (world itself for a marker): the label goes on beyond
    std::string text;
    glm::vec3 color;
};

// Where a directional light is drawn: as a sun kSunDistance out along its direction from the
// model's origin, with an arrow (in Gizmos::arrows) showing the way its light travels.
constexpr float kSunDistance = 2.4f;  // world units: outside the unit sphere and the arrows at a pick

struct Marker {
    glm::vec3 position;
    float radius;  // world units
    glm::vec3 color;
};

struct Gizmos {
    std::vector<Arrow> arrows;
    std::vector<Label> labels;  // the arrows' first, then the markers'
    std::vector<LineSegment> hedgehogs;
    std::vector<Marker> markers;  // every light that shines (while the arrows are shown), the observed eye
};

Gizmos build_gizmos(const LabState& state, const FrameInfo& info, const Mesh& mesh);

// The overlays' widths on screen for a frame: they grow with the UI scale and the output's size.
OverlayStyle overlay_style(const FrameInfo& info);

// Draws the 3D overlays of a frame from info.viewer: hedgehogs, arrows, markers.
void draw_overlay_geometry(const FrameInfo& info, const Gizmos& gizmos, OverlayRenderer& overlays);

// Framebuffer pixel (top-left origin) of a world point as the view shows it, or nullopt behind the eye.
std::optional<glm::vec2> project_to_pixel(const FrameInfo& info, glm::vec3 world);

}  // namespace shadelab
