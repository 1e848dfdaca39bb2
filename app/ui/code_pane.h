// The code pane (show.code, key C): the code behind the picture (ui/code_view.h), with a Copy
// button, docked at the left edge like the lesson pane and as wide (ui/panel.h, panel_widths). With
// a lesson open the two share the column: the lesson above, the code below. So the panel keeps
// the width it has beside a lesson, and the 3D view gives way to neither more than it did.
#pragma once
#include "ui/code_view.h"
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/ui_state.h"

#include <imgui.h>

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace shadelab {

constexpr float kCodePaneWidth = 390.0f;           // points, before the UI scale: the lesson pane's width
constexpr float kSidePaneShareBesideCode = 0.45f;  // of the column's height, the rest the code's

class CodePane {
public:
    explicit CodePane(std::filesystem::path shader_directory) : shader_directory_(std::move(shader_directory)) {}

    // The pane at top_left (ImGui points), size large: for the pick's half of the state.
    // Its Copy button puts code_text of the lines shown on ImGui's clipboard; ui.code.shown
    // records what was drawn. When a lesson's highlight changes, its first line is scrolled into
    // view; else, when the state takes another branch, the first line of the branch now taken.
    // mesh_has_tangent_frame: whether the mesh drawn can take a normal map (its program variant).
    void draw(const LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts,
              bool mesh_has_tangent_frame, ImVec2 top_left, ImVec2 size);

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
