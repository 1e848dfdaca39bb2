#include "ui/view_framing.h"

#include "core/camera_control.h"
#include "core/framing.h"
#include "core/transforms.h"
#include "ui/view_labels.h"

namespace shadelab {

float frame_view(const LabState& state, UiState& ui, const FrameInfo& info, const Gizmos& gizmos, const Mesh& mesh,
                 const UiFonts& fonts, const std::vector<Rect>& reserved) {
    if (!ui.framing.follow || ui.drag == Drag::MovePick) return ui.framing.lens;  // the pick under the mouse
    std::vector<FramingPoint> points = object_points(mesh, model_matrix(state), info.view_scale);
    for (const Label& label : gizmos.labels) {
        const bool marker = label.world == label.from;
        if (marker && !state.show.observer) continue;  // the light may be far off; only the observer shows it whole
        points.push_back({label.world, label_room(label, info, fonts), true});
    }
    std::vector<Rect> in_view;
    const glm::vec2 corner = info.view_top_left();
    for (const Rect& r : reserved) in_view.push_back({r.min - corner, r.max - corner});
    ui.framing.lens = fitting_lens(viewing_camera(state, info.view.aspect()), info.view.size, points, in_view);
    return ui.framing.lens;
}

void notice_camera_set(const LabState& state, UiState& ui) {
    if (state.camera != ui.framing.camera) ui.framing.follow = true;
}

void remember_camera(const LabState& state, UiState& ui) { ui.framing.camera = state.camera; }

}  // namespace shadelab
