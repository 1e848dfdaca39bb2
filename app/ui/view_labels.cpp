#include "ui/view_labels.h"

#include "ui/imgui_color.h"
#include "ui/text_style.h"
#include "ui/theme.h"
#include "ui/view_text.h"

#include <glm/gtc/constants.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

constexpr float kGap = 4.0f;   // design points between a label and its anchor, or another label
constexpr float kHalo = 1.5f;  // design points of halo around a name
constexpr float kBoxPadding = 4.0f;

float gap(const FrameInfo& info) { return kGap * info.view_scale; }

// A name's size in framebuffer pixels, in the label font.
glm::vec2 text_size(const std::string& text, const FrameInfo& info, ImFont* font) {
    const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, text.c_str());
    return glm::vec2(size.x, size.y) * info.pixels_per_point;
}

std::string joined(const std::vector<LabelPart>& parts, const char* between = "") {
    std::string text;
    for (const LabelPart& p : parts) text += (text.empty() ? "" : between) + p.text;
    return text;
}

// The numbers at the pick, one line each (the selected light's).
std::vector<LabelPart> pick_numbers(const LabState& state, const Readout& r) {
    const LightingTerms& t = r.selected_light().terms;
    const bool phong = state.lighting == Lighting::Phong;
    return {{"n·l " + fixed(t.n_dot_l, 2, 5), std::nullopt},
            {(phong ? "r·v " : "n·h ") + fixed(phong ? t.r_dot_v : t.n_dot_h, 2, 5), std::nullopt}};
}

glm::vec2 numbers_size(const std::vector<LabelPart>& lines, const FrameInfo& info, const UiFonts& fonts) {
    glm::vec2 size(0.0f);
    for (const LabelPart& line : lines) {
        const glm::vec2 s = text_size(line.text, info, fonts.mono);
        size = {std::max(size.x, s.x), size.y + s.y};
    }
    return size + glm::vec2(2.0f * kBoxPadding * info.view_scale);
}

// The arrow from a view's edge toward a point beyond it, in screen directions (y grows down).
const char* toward(glm::vec2 beyond) {
    static const char* const kArrows[8] = {"→", "↘", "↓", "↙", "←", "↖", "↑", "↗"};
    const float eighths = std::atan2(beyond.y, beyond.x) / (glm::pi<float>() / 4.0f);
    return kArrows[(int(std::lround(eighths)) + 8) % 8];
}

}  // namespace

glm::vec2 label_room(const Label& label, const FrameInfo& info, const UiFonts& fonts) {
    const glm::vec2 size = text_size(label.text, info, fonts.heading);
    return {0.5f * size.x + gap(info), size.y + gap(info)};
}

std::vector<ViewLabel> place_view_labels(const LabState& state, const FrameInfo& info, const Gizmos& gizmos,
                                         const UiFonts& fonts, const std::vector<Rect>& obstacles) {
    const Rect bounds = info.view_rect().grown(-2.0f * info.view_scale);
    std::vector<LabelRequest> requests;
    std::vector<LabelSegment> arrows;
    for (const Label& label : gizmos.labels) {
        const auto anchor = project_to_pixel(info, label.world), from = project_to_pixel(info, label.from);
        if (!anchor || !from) continue;
        const glm::vec3 direction = label.world - label.from;
        // A marker beyond the view (a light far off) is named at the nearest point of its edge, with
        // an arrow the way it lies.
        const glm::vec2 edge = glm::clamp(*anchor, bounds.min, bounds.max);
        const bool beyond = label.world == label.from && edge != *anchor;
        requests.push_back({{{beyond ? label.text + " " + toward(*anchor - edge) : label.text, label.color}},
                            beyond ? edge : *anchor,
                            beyond ? *anchor - edge : *anchor - *from,
                            glm::length(direction) > 0.0f ? glm::normalize(direction) : glm::vec3(0.0f)});
        if (glm::length(direction) > 0.0f) arrows.push_back({*from, *anchor});
    }
    // Those at the edge go first: they have the least room, and the arrows' names find another place.
    std::stable_partition(requests.begin(), requests.end(), [&](const LabelRequest& r) {
        return r.direction == glm::vec3(0.0f) && glm::length(r.away) > 0.0f;
    });
    const float coincide = 0.6f * text_size("n", info, fonts.heading).y;
    std::vector<LabelRequest> merged = merge_coincident(requests, coincide);
    std::vector<glm::vec2> sizes;
    for (const LabelRequest& r : merged) sizes.push_back(text_size(joined(r.parts), info, fonts.heading));

    // The numbers go last, where the arrows are not: opposite their mean direction on screen.
    const std::optional<glm::vec2> pick = info.readout.hit && state.show.gizmos
                                              ? project_to_pixel(info, info.world_readout.at.world_position)
                                              : std::nullopt;
    if (pick) {
        glm::vec2 arrows_way(0.0f);
        for (const LabelSegment& a : arrows)
            if (glm::length(a.to - a.from) > 1e-3f) arrows_way += glm::normalize(a.to - a.from);
        const std::vector<LabelPart> lines = pick_numbers(state, info.readout);
        merged.push_back({lines, *pick, glm::length(arrows_way) > 1e-3f ? -arrows_way : glm::vec2(-1.0f, 1.0f), {}});
        sizes.push_back(numbers_size(lines, info, fonts));
    }
    const std::vector<LabelPlace> places = place_labels(merged, sizes, bounds, obstacles, arrows, gap(info));
    std::vector<ViewLabel> labels;
    for (std::size_t i = 0; i < merged.size(); ++i) {
        const bool numbers = pick && i + 1 == merged.size();
        // The numbers are a help, not a name: left out where they would cover something.
        if (numbers && !places[i].free) continue;
        labels.push_back({merged[i].parts, places[i].rect, numbers});
    }
    return labels;
}

void draw_view_labels(const std::vector<ViewLabel>& labels, const FrameInfo& info, const UiFonts& fonts) {
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const float points = 1.0f / info.pixels_per_point, ui = info.view_scale * points;
    for (const ViewLabel& label : labels) {
        const ImVec2 min(label.rect.min.x * points, label.rect.min.y * points);
        const ImVec2 max(label.rect.max.x * points, label.rect.max.y * points);
        if (label.numbers) {
            draw_view_box(list, min, max, 3.0f * ui);
            float y = min.y + kBoxPadding * ui;
            for (const LabelPart& line : label.parts) {
                list->AddText(fonts.mono, fonts.mono->FontSize, ImVec2(min.x + kBoxPadding * ui, y),
                              view_box_text_color(), line.text.c_str());
                y += fonts.mono->FontSize;
            }
            continue;
        }
        float x = min.x;
        for (const LabelPart& part : label.parts) {
            const ImU32 color = part.color ? to_imu32(*part.color) : view_box_text_color();
            draw_haloed_text(list, fonts.heading, fonts.heading->FontSize, ImVec2(x, min.y), color, part.text.c_str(),
                             kHalo * ui);
            x += fonts.heading->CalcTextSizeA(fonts.heading->FontSize, 1e9f, 0.0f, part.text.c_str()).x;
        }
    }
}

ViewLayout view_layout(const std::vector<ViewLabel>& labels, std::vector<PlacedLabel> legends, const FrameInfo& info,
                       const Gizmos& gizmos) {
    ViewLayout layout;
    layout.legends = std::move(legends);
    for (const Arrow& arrow : gizmos.arrows)
        if (const auto tip = project_to_pixel(info, arrow.origin + arrow.length * glm::normalize(arrow.direction)))
            layout.tips.push_back(*tip);
    for (const ViewLabel& label : labels)
        layout.labels.push_back({joined(label.parts, label.numbers ? " / " : ""), label.rect});
    return layout;
}

}  // namespace shadelab
