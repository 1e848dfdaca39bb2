// Sections, in the order shown: where (the space, and among several lights the selected one),
// status in words, vectors (and the point, the selected light and the eye), the light's clip-space w,
// lengths, dot products and angles, S and the terms (the selected light's), the colour of all the
// lights, colours (CPU against GPU), what the shading model did.
#include "ui/readout_view.h"

#include "core/compare.h"
#include "core/lighting.h"
#include "ui/gizmos.h"
#include "ui/fitted_widgets.h"
#include "ui/imgui_color.h"
#include "ui/text_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace shadelab {

namespace {

// CPU and GPU evaluate the same equation; beyond this many /255 they are not looking at the same point.
constexpr int kAgreeingDifference = 3;

// The readout's tables: columns as wide as their numbers, with room between them.
bool begin_table(const char* id, int columns) {
    ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(ImGui::GetFontSize() * 0.45f, 1.0f));
    const bool open = ImGui::BeginTable(id, columns, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg);
    ImGui::PopStyleVar();
    return open;
}

void right_aligned_header(const UiFonts& fonts, const char* const* names, int count) {
    ImGui::TableNextRow();
    ImGui::PushFont(fonts.mono);
    for (int i = 0; i < count; ++i) {
        ImGui::TableSetColumnIndex(i + 1);
        ImGui::TextDisabled("%6s", names[i]);
    }
    ImGui::PopFont();
}

const char* light_type_name(LightType type) { return type == LightType::Point ? "point" : "directional"; }

void where(const LabState& state, const Readout& r) {
    ImGui::Text("Lit in %s space", space_name(r.space));
    if (r.sample.lights.size() > 1)
        ImGui::Text("l, r, h and the terms below: light %d of %d (%s)", r.light + 1, int(r.sample.lights.size()),
                    light_type_name(state.lights[std::size_t(r.light)].type));
    if (r.space != state.space) note_text("(object space was asked for, but M is singular: world space is used)");
    if (r.space == Space::Object || r.space == Space::Clip)
        note_text("The arrows in the view are drawn in world space; the numbers below are in this space.");
    if (r.space == Space::Tangent)
        note_text(state.shading == Shading::Phong
                      ? "n, l, v, r, h below are in the tangent frame at the pick: x along T, y along B, z along N "
                        "(p, L and e in eye space, where the frame is built). The arrows are drawn in world space."
                      : "Flat and Gouraud shading light with the mesh's own normal, (0,0,1) in tangent space: the "
                        "numbers below are eye space's.");
}

void status(const Readout& r) {
    if (r.faces_away_from_light) status_text("Faces away from the light (n·l ≤ 0): only its ambient term.");
    if (r.faces_away_from_viewer) status_text("Faces away from the viewer (n·v ≤ 0).");
}

void vector_row(const char* label, const char* meaning, ImVec4 color, const std::optional<glm::vec3>& value,
                const char* missing) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextColored(color, "%s", label);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", meaning);
    for (int c = 0; c < 3; ++c) {
        ImGui::TableSetColumnIndex(c + 1);
        ImGui::TextUnformatted(value ? fixed((*value)[c], 3, 6).c_str() : c == 0 ? missing : "");
    }
}

// The five vectors, then the picked point's, the light's and the eye's positions, all in the
// lighting space.
void vectors(const Readout& r, const UiFonts& fonts) {
    const SurfaceSample& s = r.sample;
    const LightSample& light = r.selected_light();
    const glm::vec3 values[5] = {s.n, light.l, s.v, light.terms.r, light.terms.h};
    if (!begin_table("vectors", 4)) return;
    const char* const axes[] = {"x", "y", "z"};
    right_aligned_header(fonts, axes, 3);
    ImGui::PushFont(fonts.mono);
    for (std::size_t i = 0; i < 5; ++i) {
        const VectorStyle& style = vector_styles()[i];
        vector_row(style.label, style.meaning, to_imvec4(style.color), values[i], "");
    }
    const ImVec4 point_color = ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled);
    vector_row("p", "the picked point's position in this space", point_color, s.position, "");
    vector_row("L", "the selected light's position (a directional light: its direction) in this space", point_color,
               r.light_position, "");
    vector_row("e", "the eye's position in this space", point_color, r.eye, "at infinity");
    ImGui::PopFont();
    ImGui::EndTable();
}

// Where the light is for the projection: w = −z in eye space, and what dividing by it does.
void light_w(const Readout& r) {
    if (r.space != Space::Clip) return;
    const std::string w = "The light's clip-space w = " + fixed(r.light_clip_w) + ".";
    if (r.light_clip_w > 0.0f) {
        note_text(w.c_str());
        return;
    }
    status_text((w + (r.light_clip_w < 0.0f ? " w < 0: the light is behind the eye, and dividing by w mirrors it."
                                            : " w = 0: the light is on the eye plane, and dividing by w sends it "
                                              "to infinity."))
                    .c_str());
}

// The lengths the classic mistakes change, ‖l + v‖ for Blinn-Phong, and how far a wrong normal
// transform turns the normal.
void lengths(const LabState& state, const Readout& r) {
    const SurfaceSample& s = r.sample;
    if (state.mistake.unnormalized_halfway) {
        const std::string text = "|h| = " + fixed(glm::length(r.selected_light().terms.h)) +
                                 ": h = ½(l+v) is not normalised, so n·h and S come out too small.";
        status_text(text.c_str());
    }
    if (state.mistake.no_renormalize && state.shading == Shading::Phong) {
        const std::string text = "|n| = " + fixed(glm::length(s.n)) +
                                 ": the normal was not renormalised, so n·l and r carry its length.";
        status_text(text.c_str());
    }
    if (state.lighting == Lighting::BlinnPhong) {
        const std::string text = "‖l + v‖ = " + fixed(glm::length(r.selected_light().l + s.v)) + " = 2 cos(½∠(l,v))";
        note_text(text.c_str());
    }
    if (state.normal_transform != NormalTransform::InverseTranspose && r.normal_error) {
        const std::string text = "The normal in use is " + fixed(*r.normal_error, 1) + "° off the correct one (M⁻ᵀ).";
        status_text(text.c_str());
    }
}

void dot_products(const LabState& state, const Readout& r, const UiFonts& fonts) {
    const SurfaceSample& s = r.sample;
    const LightSample& light = r.selected_light();
    struct Row {
        const char* dot;
        float value;
        const char* angle;
        std::optional<float> degrees;
        bool used_by_s;
    };
    const bool phong = state.lighting == Lighting::Phong;
    const Row rows[4] = {
        {"n·l", light.terms.n_dot_l, "∠(n,l)", angle_degrees(s.n, light.l), false},
        {"r·v", light.terms.r_dot_v, "∠(r,v)", angle_degrees(light.terms.r, s.v), phong},
        {"n·h", light.terms.n_dot_h, "∠(n,h)", angle_degrees(s.n, light.terms.h), !phong},
        {"l·v", glm::dot(light.l, s.v), "∠(l,v)", angle_degrees(light.l, s.v), false},
    };
    if (!begin_table("dots", 5)) return;
    ImGui::PushFont(fonts.mono);
    for (const Row& row : rows) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(row.dot);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(fixed(row.value, 3, 6).c_str());
        ImGui::TableSetColumnIndex(2);
        ImGui::TextUnformatted(row.angle);
        ImGui::TableSetColumnIndex(3);
        ImGui::TextUnformatted(row.degrees ? (fixed(*row.degrees, 1, 5) + "°").c_str() : "    —");
        ImGui::TableSetColumnIndex(4);
        if (row.used_by_s) ImGui::TextColored(ImVec4(0.45f, 0.75f, 1.0f, 1.0f), "← S");
    }
    ImGui::PopFont();
    ImGui::EndTable();
}

void terms(const LabState& state, const Readout& r, const UiFonts& fonts) {
    const LightingTerms& t = r.selected_light().terms;
    const bool several = r.sample.lights.size() > 1;
    const bool phong = state.lighting == Lighting::Phong;
    ImGui::PushFont(fonts.mono);
    ImGui::TextUnformatted(phong ? "S = max(0, r·v)^α" : "S = max(0, n·h)^α'");
    char numbers[96];  // on the same line when they fit, else under the formula
    std::snprintf(numbers, sizeof numbers, "= %s^%g = %s", fixed(std::max(0.0f, phong ? t.r_dot_v : t.n_dot_h)).c_str(),
                  double(lighting_inputs(state).exponent), fixed(t.specular_factor).c_str());
    same_line_if_fits(ImGui::CalcTextSize(numbers).x);
    ImGui::TextUnformatted(numbers);
    ImGui::PopFont();

    if (several) {
        note_text("colour = Σ over the lights i of");
        note_text("          ka·C·Lᵢ + kd·max(0, n·lᵢ)·C·Lᵢ + [n·lᵢ > 0]·ks·Sᵢ·Lᵢ,");
        note_text("          the sum clamped to [0, 1]");
    } else {
        note_text("colour = ka·C·Lc + kd·max(0, n·l)·C·Lc");
        note_text("          + [n·l > 0]·ks·S·Lc, clamped to [0, 1]");
    }
    const std::pair<const char*, glm::vec3> rows[4] = {{"ambient", t.ambient},
                                                       {"diffuse", t.diffuse},
                                                       {"specular", t.specular},
                                                       {several ? "all lights" : "colour", r.sample.lit_color}};
    if (!begin_table("terms", 4)) return;
    const char* const channels[] = {"R", "G", "B"};
    right_aligned_header(fonts, channels, 3);
    ImGui::PushFont(fonts.mono);
    for (const auto& [name, value] : rows) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(name);
        for (int c = 0; c < 3; ++c) {
            ImGui::TableSetColumnIndex(c + 1);
            ImGui::TextUnformatted(fixed(value[c], 3, 6).c_str());
        }
    }
    ImGui::PopFont();
    ImGui::EndTable();
}

void swatch(const char* id, glm::vec3 color) {
    const float size = ImGui::GetFrameHeight();
    ImGui::ColorButton(id, to_imvec4(color), ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                       ImVec2(size * 1.4f, size));
}

// Which pixel the GPU colour is, when it is not the lit surface as chosen at the pick.
std::optional<std::string> gpu_caveat(const LabState& state) {
    if (state.show.heatmap) return "The view shows the heatmap, so the GPU pixel is its colour, not the lit one.";
    return std::nullopt;
}

// The compare view: every band lit at the pick, side by side; everything below is the pick's band.
void every_band(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    const std::vector<Readout>& bands = info.band_readouts;
    const int count = int(bands.size());
    if (count == 0 || !bands.front().hit) return;
    if (count == 2)
        ImGui::TextWrapped("Compare view: both halves at the pick; below, the %s half's readout (the pick is in it).",
                           info.pick_band == 0 ? "left" : "right");
    else
        ImGui::TextWrapped(
            "Compare view: the three bands at the pick; below, the %s band's readout (the pick is in it).",
            band_caption(state, info.pick_band).c_str());
    if (!begin_table("bands", count + 1)) return;
    std::vector<std::string> captions;  // short, to fit three columns
    for (int band = 0; band < count; ++band) captions.push_back(short_band_caption(state, band));
    std::vector<const char*> names;
    for (const std::string& caption : captions) names.push_back(caption.c_str());
    right_aligned_header(fonts, names.data(), count);
    const auto row = [&](const char* name, const auto& value) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(name);
        ImGui::PushFont(fonts.mono);
        for (int band = 0; band < count; ++band) {
            ImGui::TableSetColumnIndex(band + 1);
            ImGui::TextUnformatted(fixed(value(bands[std::size_t(band)]), 3, 6).c_str());
        }
        ImGui::PopFont();
    };
    using R = const Readout&;
    row("n·l", [](R r) { return r.selected_light().terms.n_dot_l; });
    row("r·v", [](R r) { return r.selected_light().terms.r_dot_v; });
    row("n·h", [](R r) { return r.selected_light().terms.n_dot_h; });
    row("S", [](R r) { return r.selected_light().terms.specular_factor; });
    const char* const channels[] = {"colour R", "colour G", "colour B"};
    for (int c = 0; c < 3; ++c) row(channels[c], [c](R r) { return r.sample.color[c]; });
    ImGui::EndTable();
    ImGui::Spacing();
}

void colours(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    const glm::vec3 cpu = info.readout.sample.color;
    swatch("##cpu", cpu);
    ImGui::SameLine();
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("CPU");
    ImGui::SameLine(0.0f, ImGui::GetFontSize() * 1.5f);
    if (!info.readout.gpu_pixel) {
        ImGui::TextDisabled("GPU pixel: not in the view");
        return;
    }
    swatch("##gpu", *info.readout.gpu_pixel);
    ImGui::SameLine();
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("GPU pixel");
    if (const auto caveat = gpu_caveat(state)) {
        note_text(caveat->c_str());
        return;
    }
    const glm::vec3 difference = glm::abs(glm::round(cpu * 255.0f) - glm::round(*info.readout.gpu_pixel * 255.0f));
    const int largest = int(std::max({difference.x, difference.y, difference.z}));
    ImGui::PushFont(fonts.mono);
    ImGui::Text("difference %d/255", largest);
    ImGui::PopFont();
    ImGui::SameLine();
    ImGui::TextDisabled("(largest of R, G, B)");
    if (largest > kAgreeingDifference)
        note_text("The pixel probably shows another part of the surface: one in front of the pick, or one that "
                  "coincides with it (a flattened model).");
}

void shading_notes(const LabState& state, const Readout& r, const UiFonts& fonts) {
    switch (state.shading) {
        case Shading::Gouraud: {
            note_text("Gouraud: the colour is interpolated from the colours lit at the triangle's vertices; "
                      "the terms above are lit at this point, as per-pixel shading would light it.");
            if (!begin_table("gouraud", 5)) break;
            const std::pair<const char*, glm::vec3> rows[2] = {{"drawn", r.sample.color},
                                                               {"per pixel", r.sample.lit_color}};
            for (const auto& [name, color] : rows) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::AlignTextToFramePadding();  // level with the swatch
                ImGui::TextUnformatted(name);
                ImGui::TableSetColumnIndex(1);
                swatch(name, color);
                ImGui::PushFont(fonts.mono);
                for (int c = 0; c < 3; ++c) {
                    ImGui::TableSetColumnIndex(c + 2);
                    ImGui::AlignTextToFramePadding();
                    ImGui::TextUnformatted(fixed(color[c], 3, 6).c_str());
                }
                ImGui::PopFont();
            }
            ImGui::EndTable();
            break;
        }
        case Shading::Flat:
            note_text("Flat: n is the face normal, and l and v are taken at the triangle's centre, so the "
                      "whole triangle gets this one colour.");
            break;
        case Shading::Phong: break;
    }
}

}  // namespace

void draw_readout(const LabState& lab_state, const FrameInfo& info, const UiFonts& fonts) {
    const Readout& r = info.readout;
    if (!r.hit) {
        note_text("Click the surface to pick a point");
        return;
    }
    every_band(lab_state, info, fonts);
    const LabState state = band_state(lab_state, info.pick_band);  // what the readout was lit with
    where(state, r);
    status(r);
    vectors(r, fonts);
    light_w(r);
    lengths(state, r);
    dot_products(state, r, fonts);
    ImGui::Spacing();
    terms(state, r, fonts);
    ImGui::Spacing();
    colours(state, info, fonts);
    shading_notes(state, r, fonts);
}

}  // namespace shadelab
