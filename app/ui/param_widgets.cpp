#include "ui/param_widgets.h"

#include "core/overloaded.h"
#include "ui/fitted_widgets.h"
#include "ui/theme.h"

#include <algorithm>
#include <imgui.h>
#include <variant>

namespace shadelab {

namespace {

void tooltip(const Param& p) {
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\n%s = %s", p.meaning.c_str(), p.name.c_str(), p.accepted().c_str());
}

// Exponents span orders of magnitude: a logarithmic slider gives the useful low range room.
bool is_logarithmic(const Param& p) { return p.max / std::max(p.min, 1e-3f) >= 1000.0f; }

}  // namespace

bool param_widget(LabState& state, PanelState& panel, const char* name, const char* label) {
    const Param* p = find_param(name);
    if (!p) return false;
    const char* shown = label ? label : p->name.c_str();
    ImGui::PushID(p->name.c_str());
    ImGui::BeginGroup();
    const Overloaded draw_widget{
        [&](const EnumAccess& a) {
            int value = a.get(state);
            bool any = false;
            ImGui::TextUnformatted(shown);
            tooltip(*p);
            for (std::size_t i = 0; i < p->words.size(); ++i) {
                if (i > 0) same_line_if_fits(radio_button_width(p->words[i].c_str()));
                if (ImGui::RadioButton(p->words[i].c_str(), &value, int(i))) any = true;
                tooltip(*p);
            }
            if (any) a.set(state, value);
            return any;
        },
        [&](const BoolAccess& a) {
            const bool c = fitted_checkbox(shown, &a(state));
            tooltip(*p);
            return c;
        },
        [&](const FloatAccess& a) {
            const ImGuiSliderFlags flags = is_logarithmic(*p) ? ImGuiSliderFlags_Logarithmic : 0;
            const bool c = ImGui::SliderFloat(fitted_label(shown).c_str(), &a(state), p->min, p->max, "%.3g",
                                              flags | ImGuiSliderFlags_AlwaysClamp);
            tooltip(*p);
            return c;
        },
        [&](const IntAccess& a) {
            const bool c = ImGui::SliderInt(fitted_label(shown).c_str(), &a(state), int(p->min), int(p->max), "%d",
                                            ImGuiSliderFlags_AlwaysClamp);
            tooltip(*p);
            return c;
        },
        [&](const Vec3Access& a) {
            glm::vec3& v = a(state);
            bool c = false;
            const std::string fitted = fitted_label(shown);
            if (p->type == ParamType::Color) c = ImGui::ColorEdit3(fitted.c_str(), &v.x, ImGuiColorEditFlags_Float);
            else
                c = ImGui::DragFloat3(fitted.c_str(), &v.x, (p->max - p->min) / 1000.0f, p->min, p->max, "%.2f",
                                      ImGuiSliderFlags_AlwaysClamp);
            tooltip(*p);
            return c;
        },
        [&](const MeshAccess& a) {
            ImGui::Text("%s: %s", shown, a(state).c_str());
            tooltip(*p);
            return false;
        },
    };
    bool changed = std::visit(draw_widget, p->access);
    ImGui::EndGroup();
    frame_if_highlighted(panel, p->name);
    ImGui::PopID();
    return changed;
}

bool is_highlighted(const PanelState& panel, std::string_view name) {
    return std::find(panel.highlight.begin(), panel.highlight.end(), name) != panel.highlight.end();
}

void frame_if_highlighted(PanelState& panel, std::string_view name) {
    if (!is_highlighted(panel, name)) return;
    if (std::find(panel.scroll_to.begin(), panel.scroll_to.end(), name) != panel.scroll_to.end()) {
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        const bool whole = ImGui::IsRectVisible(min, ImVec2(min.x + 1, min.y + 1)) &&
                           ImGui::IsRectVisible(ImVec2(max.x - 1, max.y - 1), max);
        if (!whole) ImGui::SetScrollHereY(0.25f);
        panel.scroll_to.clear();  // the first one met, once
    }
    const float pad = ImGui::GetStyle().ItemSpacing.y * 0.5f + 1.0f;
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    ImGui::GetWindowDrawList()->AddRect(ImVec2(min.x - pad, min.y - pad), ImVec2(max.x + pad, max.y + pad),
                                        ImGui::GetColorU32(palette().highlight), 4.0f, 0, 2.0f);
}

}  // namespace shadelab
