#include "ui/fitted_widgets.h"

#include <cfloat>
#include <cstring>
#include <imgui.h>

namespace shadelab {

namespace {

// The part of an ImGui label that is shown (before any "##").
std::string shown_part(const char* label) {
    const char* id = std::strstr(label, "##");
    return id ? std::string(label, id) : std::string(label);
}

}  // namespace

void same_line_if_fits(float width) {
    const float right = ImGui::GetCursorScreenPos().x + ImGui::GetContentRegionAvail().x;  // this line's end
    ImGui::SameLine();
    if (ImGui::GetCursorScreenPos().x + width > right + 0.5f) ImGui::NewLine();
}

float radio_button_width(const char* label) {
    const ImGuiStyle& style = ImGui::GetStyle();
    return ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(shown_part(label).c_str()).x;
}

float button_width(const char* label) {
    return ImGui::CalcTextSize(shown_part(label).c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

bool fitted_checkbox(const char* label, bool* value) {
    const std::string text = shown_part(label);
    if (radio_button_width(label) <= ImGui::GetContentRegionAvail().x) return ImGui::Checkbox(label, value);
    const bool changed = ImGui::Checkbox(("##" + std::string(label)).c_str(), value);
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextWrapped("%s", text.c_str());
    return changed;
}

std::string fitted_label(const char* label) {
    const std::string text = shown_part(label);
    const float room = ImGui::GetContentRegionAvail().x - ImGui::CalcItemWidth() - ImGui::GetStyle().ItemInnerSpacing.x;
    if (text.empty() || ImGui::CalcTextSize(text.c_str()).x <= room) return label;
    ImGui::TextUnformatted(text.c_str());
    ImGui::SetNextItemWidth(-FLT_MIN);
    return "##" + std::string(label);
}

}  // namespace shadelab
