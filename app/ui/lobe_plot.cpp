#include "ui/lobe_plot.h"

#include "core/lighting.h"
#include "core/lobe.h"
#include "ui/gizmos.h"
#include "ui/imgui_color.h"
#include "ui/imgui_session.h"
#include "ui/text_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace shadelab {

namespace {

constexpr float kMaxDegrees = 90.0f;  // the x axis: θ = ∠(r,v) from 0 to 90°
constexpr int kTickDegrees = 15;

float degrees_of(float cosine) { return glm::degrees(std::acos(std::clamp(cosine, -1.0f, 1.0f))); }

// The plotting rectangle in screen points; S = 1 at the top.
struct PlotArea {
    ImVec2 min, max;
    ImVec2 at(float theta, float s) const {
        return {min.x + (max.x - min.x) * theta / kMaxDegrees, max.y - (max.y - min.y) * s};
    }
};

void draw_axes(ImDrawList* list, const PlotArea& a) {
    const ImU32 grid = IM_COL32(255, 255, 255, 26), axis = IM_COL32(190, 190, 190, 255);
    const ImU32 ink = ImGui::GetColorU32(ImGuiCol_Text);
    const float font = ImGui::GetFontSize();
    list->AddRectFilled(a.min, a.max, IM_COL32(20, 22, 28, 255));
    for (int d = kTickDegrees; d <= int(kMaxDegrees); d += kTickDegrees)
        list->AddLine(a.at(float(d), 0.0f), a.at(float(d), 1.0f), grid);
    for (const float s : {0.25f, 0.5f, 0.75f, 1.0f}) list->AddLine(a.at(0.0f, s), a.at(kMaxDegrees, s), grid);
    list->AddLine(a.at(0.0f, 0.0f), a.at(kMaxDegrees, 0.0f), axis, 1.5f);
    list->AddLine(a.at(0.0f, 0.0f), a.at(0.0f, 1.0f), axis, 1.5f);

    char text[16];
    for (int d = 0; d <= int(kMaxDegrees); d += kTickDegrees) {
        const ImVec2 p = a.at(float(d), 0.0f);
        list->AddLine(p, ImVec2(p.x, p.y + 4.0f), axis, 1.5f);
        std::snprintf(text, sizeof text, "%d°", d);
        const float w = ImGui::CalcTextSize(text).x;
        list->AddText(ImVec2(p.x - w * 0.5f, p.y + 5.0f), ink, text);
    }
    for (const float s : {0.0f, 0.5f, 1.0f}) {
        const ImVec2 p = a.at(0.0f, s);
        list->AddLine(ImVec2(p.x - 4.0f, p.y), p, axis, 1.5f);
        std::snprintf(text, sizeof text, "%g", double(s));
        const float w = ImGui::CalcTextSize(text).x;
        list->AddText(ImVec2(p.x - 7.0f - w, p.y - font * 0.5f), ink, text);
    }
    const char* x_title = "θ = ∠(r,v)";
    const float w = ImGui::CalcTextSize(x_title).x;
    list->AddText(ImVec2((a.min.x + a.max.x - w) * 0.5f, a.max.y + 6.0f + font), ink, x_title);
    list->AddText(ImVec2(a.min.x - 7.0f - ImGui::CalcTextSize("S").x, a.at(0.0f, 0.75f).y - font * 0.5f), ink, "S");
}

// S(θ) as far as it is defined from θ = 0 (the across-plane lobe ends where no n reflects at θ).
void draw_curve(ImDrawList* list, const PlotArea& a, const std::function<std::optional<float>(float)>& lobe,
                ImU32 color, float thickness) {
    const int samples = std::max(2, int(a.max.x - a.min.x));  // one per point of width
    ImVector<ImVec2> points;
    for (int i = 0; i <= samples; ++i) {
        const float theta = kMaxDegrees * float(i) / float(samples);
        const auto s = lobe(theta);
        if (!s) break;
        points.push_back(a.at(theta, *s));
    }
    list->AddPolyline(points.Data, points.Size, color, ImDrawFlags_None, thickness);
}

void draw_marker(ImDrawList* list, const PlotArea& a, float theta, float s, ImU32 color) {
    const ImVec2 p = a.at(theta, s);
    list->AddLine(ImVec2(p.x, a.max.y), p, (color & ~IM_COL32_A_MASK) | (110u << IM_COL32_A_SHIFT), 1.0f);
    list->AddCircleFilled(p, 5.5f, IM_COL32(0, 0, 0, 220));
    list->AddCircleFilled(p, 4.0f, color);
}

void legend_row(const char* text, ImU32 color, float thickness) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float font = ImGui::GetFontSize();
    ImGui::GetWindowDrawList()->AddLine(ImVec2(p.x, p.y + font * 0.55f), ImVec2(p.x + font * 1.6f, p.y + font * 0.55f),
                                        color, thickness);
    ImGui::SetCursorScreenPos(ImVec2(p.x + font * 2.0f, p.y));
    ImGui::TextWrapped("%s", text);
}

std::string pick_caption(const LabState& state, const Readout& readout, float theta) {
    const LightingTerms& t = readout.selected_light().terms;
    char text[256];
    std::snprintf(text, sizeof text,
                  "At the pick: θ = ∠(r,v) = %.1f°, ∠(l,v) = %.1f°; Phong S = %.3f, Blinn-Phong S = %.3f "
                  "(∠(n,h) = %.1f°).",
                  double(theta), double(angle_degrees(readout.selected_light().l, readout.sample.v).value_or(0.0f)),
                  double(readout.phong_factor), double(readout.blinn_factor), double(degrees_of(t.n_dot_h)));
    std::string caption = text;
    if (theta > kMaxDegrees) caption += " θ past 90° is off the plot (S = 0 for Phong).";
    if (state.mistake.unnormalized_halfway)
        caption += " With h = ½(l+v) unnormalised, n·h and the Blinn-Phong S are too small.";
    return caption;
}

}  // namespace

void draw_lobe_plot(const LabState& state, const Readout& readout) {
    const float font = ImGui::GetFontSize();
    const float alpha = state.exponent, alpha_blinn = blinn_exponent(state);
    const bool phong_in_use = state.lighting == Lighting::Phong;
    const ImU32 phong_color = to_imu32(vector_styles()[3].color);  // r: Phong measures r·v
    const ImU32 blinn_color = to_imu32(vector_styles()[4].color);  // h: Blinn-Phong measures n·h
    const ImU32 across_color = (blinn_color & ~IM_COL32_A_MASK) | (150u << IM_COL32_A_SHIFT);
    const auto phong = [alpha](float theta) { return std::optional(phong_lobe(theta, alpha)); };
    const auto blinn = [alpha_blinn](float theta) { return std::optional(blinn_lobe_in_plane(theta, alpha_blinn)); };
    const float angle_l_v = readout.hit ? angle_degrees(readout.selected_light().l, readout.sample.v).value_or(0.0f)
                                        : 0.0f;
    const auto across = [=](float theta) { return blinn_lobe_across(theta, alpha_blinn, angle_l_v); };

    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x, height = 170.0f * design_scale(font);
    ImGui::InvisibleButton("lobe_plot", ImVec2(width, height));
    const bool hovered = ImGui::IsItemHovered();
    const PlotArea area{ImVec2(origin.x + font * 2.4f, origin.y + font * 0.6f),
                        ImVec2(origin.x + width - font * 1.0f, origin.y + height - font * 2.6f)};
    ImDrawList* list = ImGui::GetWindowDrawList();
    draw_axes(list, area);

    list->PushClipRect(ImVec2(area.min.x, area.min.y - 6.0f), ImVec2(area.max.x + 6.0f, area.max.y), true);
    if (readout.hit) draw_curve(list, area, across, across_color, 1.5f);
    // The model in use thick and underneath, the other thin on top: visible even where they coincide.
    if (phong_in_use) {
        draw_curve(list, area, phong, phong_color, 3.5f);
        draw_curve(list, area, blinn, blinn_color, 1.5f);
    } else {
        draw_curve(list, area, blinn, blinn_color, 3.5f);
        draw_curve(list, area, phong, phong_color, 1.5f);
    }
    const float theta = readout.hit ? degrees_of(readout.selected_light().terms.r_dot_v) : 0.0f;
    if (readout.hit && theta <= kMaxDegrees) {
        draw_marker(list, area, theta, std::min(1.0f, readout.blinn_factor), blinn_color);
        draw_marker(list, area, theta, std::min(1.0f, readout.phong_factor), phong_color);
    }
    list->PopClipRect();

    if (hovered) {
        const float at = std::clamp((ImGui::GetIO().MousePos.x - area.min.x) / (area.max.x - area.min.x), 0.0f, 1.0f) *
                         kMaxDegrees;
        list->AddLine(area.at(at, 0.0f), area.at(at, 1.0f), IM_COL32(255, 255, 255, 90));
        ImGui::SetTooltip("θ = %.1f°\nPhong  cos^α(θ) = %.3f\nBlinn-Phong in the plane of l and v  cos^α′(θ/2) = %.3f",
                          double(at), double(phong_lobe(at, alpha)), double(blinn_lobe_in_plane(at, alpha_blinn)));
    }

    char text[128];
    std::snprintf(text, sizeof text, "Phong  cosᵅ(θ),  α = %g%s", double(alpha), phong_in_use ? "  (in use)" : "");
    legend_row(text, phong_color, phong_in_use ? 3.5f : 1.5f);
    std::snprintf(text, sizeof text, "Blinn-Phong, n in the plane of l and v,  α′ = %g%s", double(alpha_blinn),
                  phong_in_use ? "" : "  (in use)");
    legend_row(text, blinn_color, phong_in_use ? 1.5f : 3.5f);
    if (!readout.hit) {
        note_text("Pick a point to mark it on the curves and to see Blinn-Phong across the plane of l and v.");
        return;
    }
    std::snprintf(text, sizeof text, "Blinn-Phong, n across that plane (∠(l,v) = %.1f°)", double(angle_l_v));
    legend_row(text, across_color, 1.5f);
    note_text(pick_caption(state, readout, theta).c_str());
}

}  // namespace shadelab
