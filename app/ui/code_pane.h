// The code pane (show.code, key C): the code behind the picture (ui/code_view.h), docked between
// the 3D view and the panel, as tall as the window, with a Copy button. The 3D view gives way to it
// like to the panel (ui/panel.h, panel_widths).
#pragma once
#include "ui/code_view.h"
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/ui_state.h"

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace shadelab {

constexpr float kCodePaneWidth = 520.0f;  // points, before the UI scale (as UiState::panel_width)

class CodePane {
public:
    explicit CodePane(std::filesystem::path shader_directory) : shader_directory_(std::move(shader_directory)) {}

    // The pane at framebuffer x (ImGui points), width wide: for the pick's half of the state.
    // Its Copy button puts code_text of the lines shown on ImGui's clipboard; ui.code.shown
    // records what was drawn. When a lesson's highlight changes, its first line is scrolled into
    // view; else, when the state takes another branch, the first line of the branch now taken.
    void draw(const LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts, float x, float width);

private:
    const StageListings& listings(const SurfaceVariant& variant);
    // The line to scroll into view this frame, if any (see draw).
    std::optional<std::size_t> line_to_show(const std::vector<CodeLine>& lines,
                                            const std::vector<std::string>& highlight);

    std::filesystem::path shader_directory_;
    std::map<SurfaceVariant, StageListings> listings_;  // the shader files are read once per variant
    std::vector<std::string> highlight_;                // the lesson's highlight and
    std::set<std::string> taken_;                       // the tags of the branches taken, in the last frame
};

}  // namespace shadelab
