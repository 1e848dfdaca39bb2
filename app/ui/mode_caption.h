// Saying what changed: a key or a control that changes a mode (shading, lighting, viewer, space,
// normal transform, light attachment, the overlays, the classic mistakes) shows a short caption of
// the new mode at the top of the view for a moment, "Blinn-Phong lighting: S = (n·h)^α′" or
// "Clip space: don't light here". A lesson step or a script's `set` changes modes without one.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/ui_state.h"

#include <string>

namespace shadelab {

constexpr float kCaptionSeconds = 2.0f;  // shown this long (by ImGui's clock), fading over the last half second

// The captions of the modes that differ between before and after, joined by "  ·  "; "" for none.
std::string mode_caption(const LabState& before, const LabState& after);

// Starts ui.caption when a mode changed from before to after.
void caption_changes(const LabState& before, const LabState& after, UiState& ui);

// Draws the caption while it lasts, and counts it down by this frame's time.
void draw_mode_caption(UiState& ui, const FrameInfo& info, const UiFonts& fonts);

}  // namespace shadelab
