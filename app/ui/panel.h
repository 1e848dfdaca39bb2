// The side panel: every parameter of the lab, grouped as a lesson talks about them, with the
// readout at the pick on top. Docked to the right edge, so a resize keeps its layout.
#pragma once
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/side_pane.h"
#include "ui/ui_state.h"

#include <string>
#include <vector>

namespace shadelab {

// The panel's groups, top to bottom: the title of its header, the parameters it holds (a lesson
// step that highlights one opens it), and whether it is open at first.
struct PanelGroup {
    const char* title;
    std::vector<std::string> keys;
    bool open_at_first;
};
inline constexpr const char* kReadoutGroup = "Readout at the pick";  // the first; it can be pinned
const std::vector<PanelGroup>& panel_groups();
// Whether a step with this highlight (its highlight and what its task checks) points at the group,
// which then opens: one of the group's parameters, or for the readout a readout value.
bool points_at(const PanelGroup& group, const std::vector<std::string>& highlight);

// The widths in ImGui points of the panel (right) and the side pane (left), 0 when hidden: their
// design widths grown with the font (UI scale), both narrowed in a window too small for them.
struct PanelWidths {
    float panel = 0.0f;
    float pane = 0.0f;       // the left column: the side pane, the code pane (ui/code_pane.h), or both
    bool side_pane = false;  // the side pane is in it,
    bool code_pane = false;  // and the code pane, below it when both are
};
PanelWidths panel_widths(const UiState& ui, const SidePane* pane, bool code_pane);

// The ImGui windows of the panel and of the side pane.
constexpr const char* kPanelWindowName = "ShadeLab";
constexpr const char* kSidePaneWindowName = "##side pane";

void draw_panel(float width, LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts);

// A side pane docked at the top left corner, width x height.
void draw_side_pane(SidePane& pane, float width, float height, LabState& state, UiState& ui, const FrameInfo& info,
                    const UiFonts& fonts);

}  // namespace shadelab
