// One frame of the lab, the same in the window and headless: input from ImGui's IO, the 3D view
// (surface, split view or heatmap, hedgehogs, arrows at the pick; antialiased, framed to what it
// has to show), its labels and legends, then the panels. A frame is a function of the lab state
// and the UI state.
#pragma once
#include "core/mesh.h"
#include "render/multisample_target.h"
#include "render/overlay_renderer.h"
#include "render/renderer.h"
#include "ui/code_pane.h"
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/side_pane.h"
#include "ui/ui_state.h"

#include <filesystem>
#include <optional>

namespace shadelab {

struct Gizmos;

class LabView {
public:
    explicit LabView(const std::filesystem::path& shader_directory);

    // Between ImGuiSession::new_frame() and render(). May change the state (panel, mouse, keys).
    // The frame is drawn into the framebuffer `destination` (0: the window's, or OSMesa's), which
    // is left bound for ImGui to draw the panels on.
    void frame(LabState& state, glm::ivec2 framebuffer_size, const UiFonts& fonts, GLuint destination = 0);

    // Shows mesh as the one state.mesh and state.tessellation name (it was loaded already).
    void use_mesh(const LabState& state, Mesh mesh);

    // Picks the surface under a framebuffer pixel (top-left origin) of the last frame's view.
    bool pick_pixel(LabState& state, glm::vec2 pixel);

    UiState ui;
    SidePane* side_pane = nullptr;  // shown at the left while the panels are (not owned)
    const FrameInfo& info() const { return info_; }

    // What the last frame drew under the panels, for ImGuiSession::render.
    const PanelBackdrop* panel_backdrop() const { return &backdrop_; }

    // The 3D view's rectangle for a framebuffer, between the side pane and the panel when shown.
    // code_pane: whether the code pane is shown (state.show.code).
    Viewport view_viewport(glm::ivec2 framebuffer_size, float pixels_per_point, bool code_pane) const;

private:
    void sync_mesh(LabState& state);
    void update_readout(const LabState& state);
    // The 3D view: the surface and the overlays, antialiased, resolved into destination.
    void draw_view(const LabState& state, const Gizmos& gizmos, GLuint destination);
    // The colour the GPU drew under the pick, read back before the overlays cover it; nothing when
    // there is no pick or it projects outside the 3D view.
    std::optional<glm::vec3> surface_pixel_at_pick();

    Renderer renderer_;
    CodePane code_pane_;
    OverlayRenderer overlays_;
    MultisampleTarget target_;
    Mesh mesh_;
    std::string mesh_name_;  // what mesh_ was built from
    int mesh_tessellation_ = 0;
    FrameInfo info_;
    PanelBackdrop backdrop_;
};

}  // namespace shadelab
