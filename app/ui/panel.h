// The side panel: every parameter of the lab, grouped as a lesson talks about them, with the
// readout at the pick on top. Docked to the right edge, so a resize keeps its layout.
// Below it, the few text styles that the panel's sections (readout_view, matrix_view,
// lobe_plot) share, so that every warning and note in the panel looks the same.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/side_pane.h"
#include "ui/ui_state.h"

#include <string>

namespace shadelab {

// The widths in ImGui points of the panel (right) and the side pane (left), 0 when hidden: their
// design widths grown with the font (UI scale), both narrowed in a window too small for them.
struct PanelWidths {
    float panel = 0.0f;
    float pane = 0.0f;
};
PanelWidths panel_widths(const UiState& ui, const SidePane* pane);

void draw_panel(float width, LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts);

// A side pane docked at the left edge, as tall as the window.
void draw_side_pane(SidePane& pane, float width, LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts);

// Shared by the panel's sections.
void warning_box(const char* text);          // amber text in an amber frame, wrapped to the panel
void note_text(const char* text);            // a quieter wrapped line: explanations, hints
void status_text(const char* text);          // an amber wrapped line: what is happening at the pick
ImVec4 to_imvec4(glm::vec3 linear_rgb);
std::string fixed(float value, int decimals = 3, int width = 0);   // printf %*.*f, never "-0.000"

}  // namespace shadelab
