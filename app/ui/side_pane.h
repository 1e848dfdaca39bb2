// Something shown beside the 3D view, docked at the window's left edge: the lesson pane is one.
// The ui layer only knows this interface, so it never depends on the lessons above it.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/ui_state.h"

namespace shadelab {

class SidePane {
public:
    virtual ~SidePane() = default;
    // After the input, before the 3D view: react to it (ui.step_request) and change the state.
    virtual void update(LabState& state, UiState& ui) = 0;
    // Every frame, shown or hidden, once the readout at the pick is known.
    virtual void observe(const LabState& state, const FrameInfo& info) = 0;
    // After the 3D view, inside an ImGui window that fills the pane.
    virtual void draw(LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts) = 0;
    virtual float width_in_points() const = 0;  // before the font's growth (like UiState::panel_width)
};

}  // namespace shadelab
