#include "ui/text_style.h"

#include "ui/theme.h"

#include <cmath>
#include <cstdio>
#include <imgui.h>

namespace shadelab {

void warning_box(const char* text) {
    const float pad = ImGui::GetStyle().FramePadding.x;
    const float width = ImGui::GetContentRegionAvail().x;
    const ImVec2 text_size = ImGui::CalcTextSize(text, nullptr, false, width - 2.0f * pad);
    const ImVec2 top = ImGui::GetCursorScreenPos();
    const ImVec2 bottom(top.x + width, top.y + text_size.y + 2.0f * pad);
    ImGui::Dummy(ImVec2(width, bottom.y - top.y));
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->AddRectFilled(top, bottom, IM_COL32(90, 62, 14, 150), 4.0f);
    list->AddRect(top, bottom, ImGui::GetColorU32(palette().warning), 4.0f);
    list->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(top.x + pad, top.y + pad),
                  ImGui::GetColorU32(palette().warning), text, nullptr, width - 2.0f * pad);
}

void note_text(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, palette().note);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

void status_text(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, palette().warning);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

std::string fixed(float value, int decimals, int width) {
    const float step = 0.5f * std::pow(10.0f, -float(decimals));
    char text[48];
    std::snprintf(text, sizeof text, "%*.*f", width, decimals, double(std::abs(value) < step ? 0.0f : value));
    return text;
}

}  // namespace shadelab
