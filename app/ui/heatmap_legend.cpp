#include "ui/heatmap_legend.h"

#include "core/colormap.h"
#include "ui/axis_ticks.h"
#include "ui/imgui_color.h"
#include "ui/theme.h"
#include "ui/view_legend.h"
#include "ui/view_text.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace shadelab {

namespace {

constexpr int kBarSegments = 64;

// The 3D view in ImGui points (top-left origin); info.view is in framebuffer pixels, GL origin bottom-left.
struct ViewRect {
    float left, top, right, bottom;
};

ViewRect view_rect(const FrameInfo& info) {
    const float points = 1.0f / info.pixels_per_point;
    const Rect v = info.view_rect();
    return {v.min.x * points, v.min.y * points, v.max.x * points, v.max.y * points};
}

Rect to_pixels(ImVec2 min, ImVec2 max, const FrameInfo& info) {
    return {glm::vec2(min.x, min.y) * info.pixels_per_point, glm::vec2(max.x, max.y) * info.pixels_per_point};
}

std::string tick_text(int degrees) {  // angles past the scale show its end colour
    char text[16];
    std::snprintf(text, sizeof text, degrees == int(kHeatmapMaxDegrees) ? "≥%d°" : "%d°", degrees);
    return text;
}

// The colour bar's geometry in ImGui points.
struct HeatmapLegend {
    ImVec2 box_min, box_max;
    ImVec2 bar_min;
    float bar_width, bar_height, line, pad;
    const char* title;
    int tick_step;
};

HeatmapLegend heatmap_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    ImFont* font = fonts.text;
    const float ui = design_scale(font->FontSize), line = font->FontSize;
    const ViewRect view = view_rect(info);
    HeatmapLegend h{};
    h.line = line;
    h.pad = 8.0f * ui;
    const float label_room = font->CalcTextSizeA(line, 1e9f, 0.0f, tick_text(90).c_str()).x * 0.5f + 4.0f * ui;
    const float frame = 2.0f * (h.pad + label_room), shortest_bar = 120.0f * ui, margin = 16.0f * ui;
    // Beside the arrow legend at the bottom left, when it is shown and leaves room; else above it.
    const auto arrows = legend_rect(state, info, fonts);
    float free_left = view.left + margin, bottom = view.bottom - 12.0f * ui;
    const float free_right = view.right - margin;
    if (arrows) {
        const float beside = arrows->max.x / info.pixels_per_point + 12.0f * ui;
        if (free_right - beside - frame >= shortest_bar) free_left = beside;
        else bottom = arrows->min.y / info.pixels_per_point - 8.0f * ui;
    }
    h.bar_height = 14.0f * ui;
    // A view too narrow even for the shortest bar gets a shorter one, not a legend cut at its edge.
    h.bar_width = std::clamp(free_right - free_left - frame, 0.0f, 420.0f * ui);
    const float box_width = h.bar_width + frame;
    const float box_height = h.pad + line + 5.0f * ui + h.bar_height + 5.0f * ui + line + h.pad;
    const float box_left = std::max(view.left + 8.0f * ui, (free_left + free_right - box_width) * 0.5f);
    const float box_top = bottom - box_height;
    h.box_min = ImVec2(box_left, box_top);
    h.box_max = ImVec2(box_left + box_width, box_top + box_height);
    h.bar_min = ImVec2(box_left + h.pad + label_room, box_top + h.pad + line + 5.0f * ui);

    h.title = "angle between the normal used and the correct one";
    if (font->CalcTextSizeA(line, 1e9f, 0.0f, h.title).x > box_width - 2.0f * h.pad)  // a narrow view
        h.title = "error of the normal used";
    const float widest_tick = font->CalcTextSizeA(line, 1e9f, 0.0f, tick_text(90).c_str()).x;
    h.tick_step = degree_tick_step(h.bar_width, widest_tick, 0.8f * line);
    return h;
}

void caption(ImDrawList* list, ImFont* font, ImVec2 at, const char* text) {
    const float ui = design_scale(font->FontSize);
    const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, text);
    draw_view_box(list, ImVec2(at.x - 5 * ui, at.y - 3 * ui), ImVec2(at.x + size.x + 5 * ui, at.y + size.y + 3 * ui),
                  4.0f * ui);
    list->AddText(font, font->FontSize, at, view_box_text_color(), text);
}

// The compare view's captions, one over each band: where each goes (ImGui points), or nothing
// when it does not fit.
constexpr float kGripHalfWidth = 5.0f;  // design points: the divider's grip, the widest part of it

struct BandCaption {
    std::string text;
    ImVec2 at;
};

// Where the bands meet in the view, in ImGui points.
std::vector<float> band_edges_in_points(const LabState& state, const FrameInfo& info) {
    std::vector<float> edges = compare_band_edges_x(state, info.view, info.viewer);
    for (float& edge : edges) edge /= info.pixels_per_point;
    return edges;
}

std::vector<BandCaption> band_captions(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    const ViewRect view = view_rect(info);
    const float ui = design_scale(fonts.text->FontSize);
    const std::vector<float> edges = band_edges_in_points(state, info);
    const std::size_t last = edges.size();
    if (last == 0) return {};  // the compare view is off
    ImFont* font = fonts.text;
    const float gap = 12.0f * ui, y = view.top + 10.0f * ui;
    const auto width_of = [&](const std::string& text) {
        return font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, text.c_str()).x;
    };
    std::vector<float> begins, ends;
    std::vector<std::string> texts;
    bool all_fit = true;
    for (std::size_t band = 0; band <= last; ++band) {
        begins.push_back(band == 0 ? view.left + 4.0f * ui : edges[band - 1] + gap);
        ends.push_back(band == last ? view.right - 4.0f * ui : edges[band] - gap);
        texts.push_back(band_caption(state, int(band)));
        all_fit = all_fit && width_of(texts.back()) <= ends.back() - begins.back();
    }
    // Where one caption does not fit, every band takes its short form, so the bands read alike; one
    // that does not fit even so is left out.
    std::vector<BandCaption> captions;
    for (std::size_t band = 0; band <= last; ++band) {
        const std::string text = all_fit ? texts[band] : short_band_caption(state, int(band));
        const float width = width_of(text), begin = begins[band], end = ends[band];
        if (width > end - begin) continue;
        // The first band's caption ends at its edge, the last one's begins at its edge, a middle one is centred.
        const float x = band == 0 ? end - width : band == last ? begin : (begin + end - width) * 0.5f;
        captions.push_back({text, ImVec2(x, y)});
    }
    return captions;
}

}  // namespace

std::optional<Rect> heatmap_legend_rect(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    if (!state.show.heatmap) return std::nullopt;
    const HeatmapLegend h = heatmap_legend(state, info, fonts);
    return to_pixels(h.box_min, h.box_max, info);
}

void draw_heatmap_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    ImFont* font = fonts.text;
    const float ui = design_scale(font->FontSize);
    const HeatmapLegend h = heatmap_legend(state, info, fonts);
    draw_view_box(list, h.box_min, h.box_max, 4.0f * ui);
    const ImU32 ink = view_box_text_color();
    const float title_width = font->CalcTextSizeA(h.line, 1e9f, 0.0f, h.title).x;
    list->AddText(font, h.line, ImVec2((h.box_min.x + h.box_max.x - title_width) * 0.5f, h.box_min.y + h.pad), ink,
                  h.title);

    const ImVec2 bar_max(h.bar_min.x + h.bar_width, h.bar_min.y + h.bar_height);
    for (int i = 0; i < kBarSegments; ++i) {
        const float t0 = float(i) / kBarSegments, t1 = float(i + 1) / kBarSegments;
        const ImU32 c0 = to_imu32(heat_color(t0)), c1 = to_imu32(heat_color(t1));
        list->AddRectFilledMultiColor(ImVec2(h.bar_min.x + t0 * h.bar_width, h.bar_min.y),
                                      ImVec2(h.bar_min.x + t1 * h.bar_width, bar_max.y), c0, c1, c1, c0);
    }
    list->AddRect(h.bar_min, bar_max, ink);

    const int max_degrees = int(kHeatmapMaxDegrees);
    for (int d = 0; d <= max_degrees; d += h.tick_step) {
        const float x = h.bar_min.x + h.bar_width * float(d) / kHeatmapMaxDegrees;
        list->AddLine(ImVec2(x, bar_max.y), ImVec2(x, bar_max.y + 4.0f * ui), ink, ui);
        const std::string text = tick_text(d);
        const float w = font->CalcTextSizeA(h.line, 1e9f, 0.0f, text.c_str()).x;
        list->AddText(font, h.line, ImVec2(x - w * 0.5f, bar_max.y + 5.0f * ui), ink, text.c_str());
    }
}

std::vector<Rect> compare_divider_rects(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    std::vector<Rect> rects;
    const float ui = design_scale(fonts.text->FontSize);
    const ViewRect view = view_rect(info);
    for (const float x : band_edges_in_points(state, info))
        rects.push_back(
            to_pixels(ImVec2(x - kGripHalfWidth * ui, view.top), ImVec2(x + kGripHalfWidth * ui, view.bottom), info));
    for (const BandCaption& c : band_captions(state, info, fonts)) {
        const ImVec2 size = fonts.text->CalcTextSizeA(fonts.text->FontSize, 1e9f, 0.0f, c.text.c_str());
        rects.push_back(to_pixels(ImVec2(c.at.x - 5 * ui, c.at.y - 3 * ui),
                                  ImVec2(c.at.x + size.x + 5 * ui, c.at.y + size.y + 3 * ui), info));
    }
    return rects;
}

void draw_compare_dividers(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const ViewRect view = view_rect(info);
    const float ui = design_scale(fonts.text->FontSize);
    const ImU32 halo = to_imu32(palette().view.label_halo), line = to_imu32(palette().view.divider);
    const std::vector<float> edges = band_edges_in_points(state, info);
    for (const float x : edges) {
        list->AddLine(ImVec2(x, view.top), ImVec2(x, view.bottom), halo, 4.0f * ui);
        list->AddLine(ImVec2(x, view.top), ImVec2(x, view.bottom), line, 2.0f * ui);
    }
    if (edges.size() == 1) {  // the grip: drag it (three bands meet at fixed thirds)
        const float x = edges.front(), middle = (view.top + view.bottom) * 0.5f;
        list->AddRectFilled(ImVec2(x - kGripHalfWidth * ui, middle - 18.0f * ui),
                            ImVec2(x + kGripHalfWidth * ui, middle + 18.0f * ui), line, 3.0f * ui);
    }
    for (const BandCaption& c : band_captions(state, info, fonts)) caption(list, fonts.text, c.at, c.text.c_str());
}

}  // namespace shadelab
