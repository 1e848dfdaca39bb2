#include "ui/view_legend.h"

#include "ui/gizmos.h"
#include "ui/imgui_color.h"
#include "ui/theme.h"
#include "ui/view_text.h"

#include <imgui.h>

namespace shadelab {

namespace {

// The legend's geometry in ImGui points: a box, and where each entry's swatch starts.
struct Legend {
    std::vector<VectorStyle> styles;
    bool one_row = false;
    float line = 0.0f;  // an entry's height
    ImVec2 min, max;    // the box
    std::vector<ImVec2> entries;
};

std::optional<Legend> legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    if (!state.show.gizmos || !info.readout.hit) return std::nullopt;
    Legend l;
    l.styles.assign(vector_styles().begin(), vector_styles().end());
    static const char* const kToLight[kMaxLights] = {"to light 1", "to light 2", "to light 3", "to light 4"};
    if (state.light_count > 1) l.styles[1].meaning = kToLight[info.readout.light];  // l, r and h are that light's
    if (state.normal_transform != NormalTransform::InverseTranspose) l.styles.push_back(correct_normal_style());
    if (state.show.tangent_frame && info.mesh_has_tangent_frame)  // as the arrows: none without them
        l.styles.insert(l.styles.end(), tangent_styles().begin(), tangent_styles().end());
    ImFont* font = fonts.text;
    const float points = 1.0f / info.pixels_per_point, ui = design_scale(font->FontSize), pad = 6.0f * ui;
    l.line = font->FontSize * 1.3f;
    const Rect view = info.view_rect();
    const float left = view.min.x * points + 12.0f * ui, bottom = view.max.y * points - 12.0f * ui;
    const auto text_width = [&](const std::string& text) {
        return font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, text.c_str()).x;
    };
    l.one_row = float(info.view.size.y) * points < 24.0f * l.line;
    if (l.one_row) {
        float x = left;
        for (const VectorStyle& s : l.styles) {
            l.entries.emplace_back(x, bottom - l.line);
            x += l.line + text_width(s.label) + 12.0f * ui;
        }
        l.min = ImVec2(left - pad, bottom - l.line - 0.5f * pad);
        l.max = ImVec2(x - pad, bottom + 0.5f * pad);
        return l;
    }
    float widest = 0.0f;
    for (const VectorStyle& s : l.styles)
        widest = std::max(widest, text_width(std::string(s.label) + "  " + s.meaning));
    const float top = bottom - l.line * float(l.styles.size());
    for (std::size_t i = 0; i < l.styles.size(); ++i) l.entries.emplace_back(left, top + l.line * float(i));
    l.min = ImVec2(left - pad, top - pad);
    l.max = ImVec2(left + l.line + widest + pad, bottom + pad);
    return l;
}

}  // namespace

std::optional<Rect> legend_rect(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    const auto l = legend(state, info, fonts);
    if (!l) return std::nullopt;
    const float ppp = info.pixels_per_point;
    return Rect{glm::vec2(l->min.x, l->min.y) * ppp, glm::vec2(l->max.x, l->max.y) * ppp};
}

void draw_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    const auto l = legend(state, info, fonts);
    if (!l) return;
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    ImFont* font = fonts.text;
    const float ui = design_scale(font->FontSize), inset = 3.0f * ui;
    draw_view_box(list, l->min, l->max, 4.0f * ui);
    for (std::size_t i = 0; i < l->styles.size(); ++i) {
        const VectorStyle& s = l->styles[i];
        const ImVec2 at = l->entries[i];
        const ImVec2 swatch_max(at.x + l->line - 2.0f * inset, at.y + l->line - inset);
        list->AddRectFilled(ImVec2(at.x, at.y + inset), swatch_max, to_imu32(s.color), 2.0f * ui);
        list->AddRect(ImVec2(at.x, at.y + inset), swatch_max, to_imu32(palette().view.outline), 2.0f * ui);
        const std::string text = l->one_row ? s.label : std::string(s.label) + "  " + s.meaning;
        list->AddText(font, font->FontSize, ImVec2(at.x + l->line, at.y + 0.1f * l->line), view_box_text_color(),
                      text.c_str());
    }
}

}  // namespace shadelab
