// How the lab frames its view (core/framing.h): while the camera is as the state, a lesson step
// or the panel set it, the lens follows what has to stay in sight between the panes: the object,
// the arrows' tips with room for their labels, and in the observer's view its two markers, all
// clear of the legends. Once the user orbits, pans or zooms by hand the lens stays as it was, so
// it never fights the mouse, until the camera is set again (R, Reset view, a step).
#pragma once
#include "ui/frame_info.h"
#include "ui/gizmos.h"
#include "ui/imgui_session.h"
#include "ui/ui_state.h"

namespace shadelab {

// The lens for this frame (and ui.framing.lens); reserved: the legends, in framebuffer pixels.
float frame_view(const LabState& state, UiState& ui, const FrameInfo& info, const Gizmos& gizmos, const Mesh& mesh,
                 const UiFonts& fonts, const std::vector<Rect>& reserved);

// Between frames the camera may be set by the panel, a script or a lesson step: then the lens
// follows again. Call before the input of a frame (the mouse turns following off itself).
void notice_camera_set(const LabState& state, UiState& ui);
// After the input and the side pane: what the next frame compares with.
void remember_camera(const LabState& state, UiState& ui);

}  // namespace shadelab
