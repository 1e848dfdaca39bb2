#include "ui/code_pane.h"

#include "core/compare.h"
#include "ui/matrix_view.h"
#include "ui/text_style.h"
#include "ui/theme.h"

#include <imgui.h>

#include <algorithm>

namespace shadelab {

namespace {

// The pane's own line as it fits the width: "  ambient  ka C L   = (0.085, 0.035, 0.025)" that is
// too wide goes on two lines, its value under it, where that value then fits; else as it is (and
// ImGui wraps it at its spaces).
std::string fitted_text(const std::string& text, float width) {
    const std::size_t equals = text.rfind(" = ");
    if (ImGui::CalcTextSize(text.c_str()).x <= width || equals == std::string::npos) return text;
    const std::string value = "    = " + text.substr(equals + 3);
    if (ImGui::CalcTextSize(value.c_str()).x > width) return text;
    const std::size_t head_end = text.find_last_not_of(' ', equals);
    return text.substr(0, head_end + 1) + "\n" + value;
}

// Text wrapped at `width` from where the cursor is (the pane scrolls sideways, so ImGui's own wrap
// would follow its widest line).
void wrapped_text(const std::string& text, float width) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
}

// A shader's line goes right of the margin that numbers it; the pane's own lines wrap to `width`,
// the pane's visible width.
void draw_line(const CodeLine& line, const UiFonts& fonts, float numbers_margin, float width, std::string& shown) {
    const Palette& colors = palette();
    const float margin = line.number > 0 || line.style == CodeStyle::Loader ? numbers_margin : 0.0f;
    shown += line.text + "\n";
    if (line.style == CodeStyle::Heading) {
        ImGui::Spacing();
        ImGui::PushFont(fonts.bold);
        wrapped_text(line.text, width);
        ImGui::PopFont();
        return;
    }
    if (line.style == CodeStyle::Note) {
        ImGui::PushStyleColor(ImGuiCol_Text, colors.note);
        wrapped_text(line.text, width);
        ImGui::PopStyleColor();
        return;
    }
    ImGui::PushFont(fonts.mono);
    const ImVec2 start = ImGui::GetCursorScreenPos();
    // A shader's lines keep their shape (the pane scrolls sideways for a long one); the pane's own
    // lines, the C++ line and the terms, wrap to the pane, so their ends are never out of sight.
    const bool wraps = line.number == 0 && line.style != CodeStyle::Loader;
    const std::string text = wraps ? fitted_text(line.text, width) : line.text;
    const ImVec2 text_size = ImGui::CalcTextSize(text.c_str(), nullptr, false, wraps ? width : -1.0f);
    const ImVec2 size(std::max(width, margin + text_size.x), text_size.y);
    ImDrawList* list = ImGui::GetWindowDrawList();
    if (line.style == CodeStyle::Taken) {
        ImVec4 fill = colors.highlight;
        fill.w = 0.22f;
        list->AddRectFilled(start, ImVec2(start.x + size.x, start.y + size.y), ImGui::GetColorU32(fill));
    }
    if (line.pointed)
        list->AddRect(start, ImVec2(start.x + size.x, start.y + size.y), ImGui::GetColorU32(colors.highlight), 0.0f, 0,
                      2.0f);
    if (line.number > 0) {
        const std::string number = std::to_string(line.number);
        const float number_width = ImGui::CalcTextSize(number.c_str()).x;
        list->AddText(ImVec2(start.x + margin - number_width - ImGui::GetFontSize() * 0.6f, start.y),
                      ImGui::GetColorU32(ImGuiCol_TextDisabled), number.c_str());
    }
    ImGui::SetCursorScreenPos(ImVec2(start.x + margin, start.y));
    const bool dim = line.style == CodeStyle::NotTaken || line.style == CodeStyle::Loader;
    if (dim) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (wraps) wrapped_text(text, width);
    else ImGui::TextUnformatted(text.c_str());
    if (dim) ImGui::PopStyleColor();
    ImGui::PopFont();
    if (line.matrix) {
        ImGui::SetCursorScreenPos(ImVec2(start.x + margin, ImGui::GetCursorScreenPos().y));
        matrix_grid("=", *line.matrix, fonts);
        for (const std::string& row : matrix_rows(*line.matrix)) shown += "  " + row + "\n";
    }
}

}  // namespace

std::optional<std::size_t> CodePane::line_to_show(const std::vector<CodeLine>& lines,
                                                  const std::vector<std::string>& highlight) {
    std::set<std::string> taken;
    for (const CodeLine& l : lines)
        if (l.style == CodeStyle::Taken) taken.insert(l.tag);
    const auto first = [&](const auto& wanted) -> std::optional<std::size_t> {
        const auto found = std::find_if(lines.begin(), lines.end(), wanted);
        return found == lines.end() ? std::nullopt : std::optional(std::size_t(found - lines.begin()));
    };
    std::optional<std::size_t> line;
    if (highlight != highlight_) line = first([](const CodeLine& l) { return l.pointed; });
    else if (!taken_.empty())
        line = first([&](const CodeLine& l) { return l.style == CodeStyle::Taken && !taken_.count(l.tag); });
    highlight_ = highlight;
    taken_ = std::move(taken);
    return line;
}

const StageListings& CodePane::listings(const SurfaceVariant& variant) {
    const auto found = listings_.find(variant);
    if (found != listings_.end()) return found->second;
    return listings_.emplace(variant, load_stage_listings(shader_directory_, variant)).first->second;
}

void CodePane::draw(const LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts,
                    bool mesh_has_tangent_frame, ImVec2 top_left, ImVec2 size) {
    const LabState half = band_state(state, info.pick_band);
    const LightingFrame frame = make_lighting_frame(half, info.view.aspect());
    const SurfaceVariant variant = surface_variant(half, frame, half.show.heatmap,
                                                   normal_mapping(half, mesh_has_tangent_frame));
    std::vector<CodeLine> lines;
    std::string error;
    try {
        lines = code_lines(half, frame, info.readout, variant, listings(variant), ui.code.highlight);
    } catch (const ShaderError& e) {
        error = e.what();
    }

    ImGui::SetNextWindowPos(top_left);
    ImGui::SetNextWindowSize(size);
    ImGui::Begin("Code behind the picture", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::Button("Copy")) ui.code.copy_requested = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Copy the pane's text to the clipboard");
    ImGui::SameLine();
    note_text("highlighted: the branches this state takes");
    ImGui::Separator();
    ui.code.shown.clear();
    if (!error.empty()) warning_box(error.c_str());
    const float width = ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ScrollbarSize;  // beside its scroll bar
    ImGui::BeginChild("##code", ImVec2(0.0f, 0.0f), false, ImGuiWindowFlags_HorizontalScrollbar);
    ImGui::PushFont(fonts.mono);
    const float margin = ImGui::CalcTextSize("0000").x;
    ImGui::PopFont();
    const std::optional<std::size_t> scroll_to = line_to_show(lines, ui.code.highlight);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (scroll_to == i) ImGui::SetScrollHereY(0.3f);
        draw_line(lines[i], fonts, margin, width, ui.code.shown);
    }
    ImGui::EndChild();
    ImGui::End();
    if (ui.code.copy_requested) {
        ImGui::SetClipboardText(code_text(lines).c_str());
        ui.code.copy_requested = false;
    }
}

}  // namespace shadelab
