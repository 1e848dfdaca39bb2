#include "ui/heatmap_legend.h"

#include "core/colormap.h"
#include "ui/imgui_color.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace shadelab {

namespace {

constexpr int kTickDegrees = 15;
constexpr int kBarSegments = 64;

// The 3D view in ImGui points (top-left origin); info.view is in framebuffer pixels, GL origin bottom-left.
struct ViewRect {
    float left, top, right, bottom;
};

ViewRect view_rect(const FrameInfo& info) {
    const float points = 1.0f / info.pixels_per_point;
    const Viewport& v = info.view;
    const float top = info.view_top_left().y;
    return {float(v.origin.x) * points, top * points, float(v.origin.x + v.size.x) * points,
            (top + float(v.size.y)) * points};
}

void caption(ImDrawList* list, ImFont* font, ImVec2 at, const char* text) {
    const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, text);
    list->AddRectFilled(ImVec2(at.x - 5, at.y - 3), ImVec2(at.x + size.x + 5, at.y + size.y + 3),
                        IM_COL32(20, 22, 26, 200), 4.0f);
    list->AddText(font, font->FontSize, at, IM_COL32(235, 235, 235, 255), text);
}

}  // namespace

void draw_heatmap_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    ImFont* font = fonts.text;
    const float ui = design_scale(font->FontSize), line = font->FontSize;
    const ViewRect view = view_rect(info);

    // Clear of the arrow legend (gizmos.cpp: bottom-left, about 250 points wide) when it is shown.
    const bool arrow_legend = state.show.gizmos && info.readout.hit;
    const float free_left = view.left + (arrow_legend ? 262.0f : 16.0f) * ui, free_right = view.right - 16.0f * ui;
    const float pad = 8.0f * ui, label_room = 22.0f * ui, bar_height = 14.0f * ui;
    const float bar_width = std::clamp(free_right - free_left - 2.0f * (pad + label_room), 120.0f * ui, 420.0f * ui);
    const float box_width = bar_width + 2.0f * (pad + label_room);
    const float box_height = pad + line + 5.0f + bar_height + 5.0f + line + pad;
    const float box_left = std::max(view.left + 8.0f, (free_left + free_right - box_width) * 0.5f);
    const float box_top = view.bottom - 12.0f * ui - box_height;
    list->AddRectFilled(ImVec2(box_left, box_top), ImVec2(box_left + box_width, box_top + box_height),
                        IM_COL32(20, 22, 26, 200), 4.0f);

    const char* title = "angle between the normal used and the correct one";
    float title_width = font->CalcTextSizeA(line, 1e9f, 0.0f, title).x;
    if (title_width > box_width - 2.0f * pad) {  // a narrow view (large UI, both panels shown)
        title = "error of the normal used";
        title_width = font->CalcTextSizeA(line, 1e9f, 0.0f, title).x;
    }
    list->AddText(font, line, ImVec2(box_left + (box_width - title_width) * 0.5f, box_top + pad),
                  IM_COL32(235, 235, 235, 255), title);

    const float bar_left = box_left + pad + label_room, bar_top = box_top + pad + line + 5.0f;
    for (int i = 0; i < kBarSegments; ++i) {
        const float t0 = float(i) / kBarSegments, t1 = float(i + 1) / kBarSegments;
        const ImU32 c0 = to_imu32(heat_color(t0)), c1 = to_imu32(heat_color(t1));
        list->AddRectFilledMultiColor(ImVec2(bar_left + t0 * bar_width, bar_top),
                                      ImVec2(bar_left + t1 * bar_width, bar_top + bar_height), c0, c1, c1, c0);
    }
    list->AddRect(ImVec2(bar_left, bar_top), ImVec2(bar_left + bar_width, bar_top + bar_height),
                  IM_COL32(200, 200, 200, 160));

    const int max_degrees = int(kHeatmapMaxDegrees);
    char text[16];
    for (int d = 0; d <= max_degrees; d += kTickDegrees) {
        const float x = bar_left + bar_width * float(d) / kHeatmapMaxDegrees;
        list->AddLine(ImVec2(x, bar_top + bar_height), ImVec2(x, bar_top + bar_height + 4.0f),
                      IM_COL32(220, 220, 220, 255));
        std::snprintf(text, sizeof text, d == max_degrees ? "≥%d°" : "%d°",
                      d);  // angles past the scale show its end colour
        const float w = font->CalcTextSizeA(line, 1e9f, 0.0f, text).x;
        list->AddText(font, line, ImVec2(x - w * 0.5f, bar_top + bar_height + 5.0f), IM_COL32(220, 220, 220, 255),
                      text);
    }
}

void draw_split_divider(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const ViewRect view = view_rect(info);
    const float points = 1.0f / info.pixels_per_point, ui = design_scale(fonts.text->FontSize);
    const float x = split_divider_x(state, info.view) * points;
    list->AddLine(ImVec2(x, view.top), ImVec2(x, view.bottom), IM_COL32(0, 0, 0, 150), 4.0f);
    list->AddLine(ImVec2(x, view.top), ImVec2(x, view.bottom), IM_COL32(240, 240, 240, 230), 2.0f);
    const float middle = (view.top + view.bottom) * 0.5f;
    list->AddRectFilled(ImVec2(x - 5.0f * ui, middle - 18.0f * ui), ImVec2(x + 5.0f * ui, middle + 18.0f * ui),
                        IM_COL32(240, 240, 240, 230), 3.0f);  // the grip: drag it

    const char* chosen = state.normal_transform == NormalTransform::Model      ? "chosen: M"
                         : state.normal_transform == NormalTransform::Cofactor ? "chosen: cof(M)"
                                                                               : "chosen: M⁻ᵀ (the same)";
    const char* correct = "correct: M⁻ᵀ";
    ImFont* font = fonts.text;
    const float gap = 12.0f * ui, y = view.top + 10.0f * ui;
    const float correct_width = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, correct).x;
    const float chosen_width = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, chosen).x;
    if (x - gap - correct_width >= view.left + 4.0f) caption(list, font, ImVec2(x - gap - correct_width, y), correct);
    if (x + gap + chosen_width <= view.right - 4.0f) caption(list, font, ImVec2(x + gap, y), chosen);
}

}  // namespace shadelab
