#include "ui/lab_view.h"

#include "core/camera_control.h"
#include "core/framing.h"
#include "core/mesh_loading.h"
#include "core/normal_map.h"
#include "core/transforms.h"
#include "ui/gizmos.h"
#include "ui/heatmap_legend.h"
#include "ui/help_overlay.h"
#include "ui/interaction.h"
#include "ui/mode_caption.h"
#include "ui/panel.h"
#include "ui/picture_export.h"
#include "ui/theme.h"
#include "ui/view_framing.h"
#include "ui/view_labels.h"
#include "ui/view_legend.h"

#include <imgui.h>

namespace shadelab {

LabView::LabView(const std::filesystem::path& shader_directory)
    : renderer_(shader_directory), code_pane_(shader_directory), overlays_(shader_directory) {}

Viewport LabView::view_viewport(glm::ivec2 framebuffer_size, float pixels_per_point, bool code_pane) const {
    const PanelWidths widths = panel_widths(ui, side_pane, code_pane);
    const int panel = int(std::lround(widths.panel * pixels_per_point)),
              pane = int(std::lround(widths.pane * pixels_per_point));
    return Viewport{{pane, 0}, {std::max(1, framebuffer_size.x - panel - pane), std::max(1, framebuffer_size.y)}};
}

void LabView::use_mesh(const LabState& state, Mesh mesh) {
    mesh_ = std::move(mesh);
    mesh_name_ = state.mesh;
    mesh_tessellation_ = state.tessellation;
    info_.mesh_error.clear();
    info_.mesh_has_tangent_frame = mesh_.has_tangent_frame();
    renderer_.set_mesh(mesh_);
}

void LabView::sync_mesh(LabState& state) {
    const bool builtin = is_builtin_mesh(state.mesh);
    if (state.mesh == mesh_name_ && (!builtin || state.tessellation == mesh_tessellation_)) return;
    const ObjLoadResult loaded = load_state_mesh(state);
    if (!loaded.mesh) {
        info_.mesh_error = loaded.errors.front() + (loaded.errors.size() > 1 ? " (and more)" : "");
        // Said in the view too, over a caption that announced the file (a drop, a recent one).
        ui.caption = {info_.mesh_error, kExportCaptionSeconds};
        if (!mesh_name_.empty()) {
            state.mesh = mesh_name_;  // keep showing the mesh we have
            return;
        }
        state.mesh = "sphere";
        return sync_mesh(state);
    }
    use_mesh(state, *loaded.mesh);
}

void LabView::update_readout(const LabState& state) {
    const LabState half = band_state(state, info_.pick_band);
    info_.readout = readout_at_pick(half, mesh_, info_.view.size);
    LabState world = half;
    world.space = Space::World;
    // The arrows are drawn from it: in tangent space the texel is in that space, so the mistake of
    // taking it as it is changes nothing there, and must not bend the arrows either.
    if (half.space == Space::Tangent) world.mistake.map_without_tbn = false;
    info_.world_readout = readout_at_pick(world, mesh_, info_.view.size);
    info_.band_readouts = band_readouts_at_pick(state, mesh_, info_.view.size);
}

// The band of the compare view that the pick is in (with any lens: the edges move with the points).
static int pick_band(const LabState& state, const FrameInfo& info) {
    return state.pick.active ? band_at(state, state.pick.position, info.view.size) : band_count(state) - 1;
}

bool LabView::pick_pixel(LabState& state, glm::vec2 pixel) {
    const Viewport& v = info_.view;
    const glm::vec2 in_view = pixel - info_.view_top_left();
    const auto hit = pick(mesh_, model_matrix(state), pixel_ray(info_.viewer, v.size, in_view));
    if (!hit) return false;
    state.pick = Pick{true, hit->object_position};
    return true;
}

std::optional<glm::vec3> LabView::surface_pixel_at_pick() {
    if (!info_.readout.hit) return std::nullopt;
    const auto pixel = project_to_pixel(info_, info_.readout.at.world_position);
    if (!pixel) return std::nullopt;
    const glm::ivec2 p(int(pixel->x), info_.framebuffer_size.y - 1 - int(pixel->y));  // the GL row of that pixel
    const Viewport& v = info_.view;  // outside it lie the panels, not the surface
    if (p.x < v.origin.x || p.y < v.origin.y || p.x >= v.origin.x + v.size.x || p.y >= v.origin.y + v.size.y)
        return std::nullopt;
    return target_.read_pixel(p);
}

void LabView::draw_view(const LabState& state, const Gizmos& gizmos, GLuint destination) {
    target_.begin(info_.framebuffer_size, ui.antialiasing ? kAntialiasingSamples : 1, destination);
    const glm::vec3 background = view_background(state, palette());
    Renderer::clear(background, info_.framebuffer_size);
    backdrop_ = PanelBackdrop{background, info_.view.origin.x, info_.view.origin.x + info_.view.size.x};
    renderer_.draw_surface(state, info_.view, info_.viewer);
    info_.readout.gpu_pixel = surface_pixel_at_pick();
    draw_overlay_geometry(info_, gizmos, overlays_);
    target_.resolve_all();
}

void LabView::frame(LabState& state, glm::ivec2 framebuffer_size, const UiFonts& fonts, GLuint destination) {
    const ImGuiIO& io = ImGui::GetIO();
    if (ui.theme != current_theme()) switch_theme(ui.theme);
    info_.framebuffer_size = framebuffer_size;
    info_.pixels_per_point = io.DisplaySize.x > 0 ? float(framebuffer_size.x) / io.DisplaySize.x : 1.0f;
    info_.view_scale = design_scale(fonts.text->FontSize) * info_.pixels_per_point;
    info_.view = view_viewport(framebuffer_size, info_.pixels_per_point, state.show.code);
    sync_mesh(state);

    notice_camera_set(state, ui);
    const LabState before_input = state;
    handle_input(state, ui, info_, [&](glm::vec2 pixel) -> std::optional<PickHit> {
        LabState probe = state;
        if (!pick_pixel(probe, pixel)) return std::nullopt;
        return closest_surface_point(mesh_, probe.pick.position);
    });
    caption_changes(before_input, state, ui);  // a key changed a mode
    const Camera after_input = state.camera;
    if (side_pane) side_pane->update(state, ui);
    // The input was read against the layout on screen; a key (Tab, L, C) or a step may have shown or
    // hidden a panel since, and this frame is drawn for the new one (not a frame late).
    info_.view = view_viewport(framebuffer_size, info_.pixels_per_point, state.show.code);
    ui.step_request = 0;
    if (state.camera != after_input) ui.framing.follow = true;  // a lesson step set it
    remember_camera(state, ui);
    sync_mesh(state);  // a shortcut or the side pane may have changed it
    info_.pick_band = pick_band(state, info_);
    // The pick's band: what the readout, the arrows, their labels and the legend show.
    const LabState half = band_state(state, info_.pick_band);
    info_.warnings = make_lighting_frame(half, info_.view.aspect()).warnings;
    for (std::string& problem : normal_map_errors(half, mesh_))  // the surface is drawn without them
        info_.warnings.push_back(std::move(problem));
    update_readout(state);
    const Gizmos gizmos = build_gizmos(half, info_, mesh_);
    std::vector<Rect> legends;
    std::vector<PlacedLabel> named_legends;
    const std::pair<const char*, std::optional<Rect>> legend_boxes[] = {
        {"the arrow legend", legend_rect(half, info_, fonts)},
        {"the heatmap legend", heatmap_legend_rect(state, info_, fonts)}};
    for (const auto& [name, rect] : legend_boxes)
        if (rect) {
            legends.push_back(*rect);
            named_legends.push_back({name, *rect});
        }
    const float lens = frame_view(state, ui, info_, gizmos, mesh_, fonts, legends);
    info_.viewer = with_lens(viewing_camera(state, info_.view.aspect()), lens);
    draw_view(state, gizmos, destination);
    if (side_pane) side_pane->observe(state, info_);  // a task may ask for the GPU pixel too

    std::vector<Rect> obstacles = legends;
    for (const Rect& r : compare_divider_rects(state, info_, fonts)) obstacles.push_back(r);
    const std::vector<ViewLabel> labels = place_view_labels(half, info_, gizmos, fonts, obstacles);
    info_.layout = view_layout(labels, std::move(named_legends), info_, gizmos);
    draw_view_labels(labels, info_, fonts);
    draw_legend(half, info_, fonts);
    if (state.compare.what != Compare::Off) draw_compare_dividers(state, info_, fonts);
    if (state.show.heatmap) draw_heatmap_legend(state, info_, fonts);
    const PanelWidths widths = panel_widths(ui, side_pane, state.show.code);
    const LabState before_panel = state;
    if (widths.panel > 0.0f) draw_panel(widths.panel, state, ui, info_, fonts);
    backdrop_.panel = widths.panel > 0.0f ? kPanelWindowName : nullptr;
    caption_changes(before_panel, state, ui);  // a control changed a mode
    const float height = ImGui::GetIO().DisplaySize.y;
    const float side_height = widths.code_pane ? std::round(height * kSidePaneShareBesideCode) : height;
    if (widths.side_pane) draw_side_pane(*side_pane, widths.pane, side_height, state, ui, info_, fonts);
    backdrop_.pane = widths.side_pane ? kSidePaneWindowName : nullptr;
    if (widths.code_pane) {
        const float top = widths.side_pane ? side_height : 0.0f;
        code_pane_.draw(state, ui, info_, fonts, mesh_.has_tangent_frame(), {0.0f, top}, {widths.pane, height - top});
    }
    draw_mode_caption(ui, info_, fonts);
    if (ui.show_help) draw_help_overlay(fonts);
    // A drag, or a widget held (a slider), is one step when it ends.
    ui.history.record(state, ui.drag != Drag::None || ImGui::IsAnyItemActive());
}

}  // namespace shadelab
