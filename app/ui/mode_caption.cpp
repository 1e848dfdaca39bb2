#include "ui/mode_caption.h"

#include "ui/theme.h"
#include "ui/view_text.h"

#include <imgui.h>

#include <algorithm>
#include <vector>

namespace shadelab {

namespace {

// "Compare view: α = 8 on the left, α = 64 on the right", or the three bands' captions left to right.
std::string compare_caption(const LabState& s) {
    if (s.compare.what == Compare::Off) return "Compare view off";
    if (band_count(s) == 3)
        return "Compare view: " + band_caption(s, 0) + ", " + band_caption(s, 1) + " and " + band_caption(s, 2) +
               ", left to right";
    return "Compare view: " + half_caption(s, Half::Left) + " on the left, " + half_caption(s, Half::Right) +
           " on the right";
}

constexpr float kFadeSeconds = 0.5f;

const char* shading_caption(Shading s) {
    switch (s) {
        case Shading::Flat: return "Flat shading: one colour per triangle";
        case Shading::Gouraud: return "Gouraud shading: lit at the vertices, colours interpolated";
        case Shading::Phong: return "Phong shading: lit at every pixel";
    }
    return "";
}

const char* space_caption(Space s) {
    switch (s) {
        case Space::Object: return "Lighting in object space";
        case Space::World: return "Lighting in world space";
        case Space::Eye: return "Lighting in eye space";
        case Space::Clip: return "Clip space: don't light here";
        case Space::Tangent: return "Lighting in tangent space";
    }
    return "";
}

const char* normal_transform_caption(NormalTransform t) {
    switch (t) {
        case NormalTransform::InverseTranspose: return "Normals by M⁻ᵀ: correct";
        case NormalTransform::Model: return "Normals by M: the classic mistake";
        case NormalTransform::Cofactor: return "Normals by cof(M) = det(M)·M⁻ᵀ";
    }
    return "";
}

const char* attach_caption(LightAttach a) {
    switch (a) {
        case LightAttach::World: return " in the world (a street light)";
        case LightAttach::Object: return " on the object (a headlight)";
        case LightAttach::Camera: return " on the camera (a flashlight)";
    }
    return "";
}

// What changed in the lights: how many shine, and each one's attachment and type.
void light_captions(const LabState& a, const LabState& b, std::vector<std::string>& changes) {
    if (a.light_count != b.light_count)
        changes.push_back(b.light_count == 1 ? "One light" : std::to_string(b.light_count) + " lights");
    for (int i = 0; i < std::min(b.light_count, kMaxLights); ++i) {
        const Light &x = a.lights[std::size_t(i)], &y = b.lights[std::size_t(i)];
        const std::string name = b.light_count == 1 ? "Light" : "Light " + std::to_string(i + 1);
        if (x.attach != y.attach) changes.push_back(name + attach_caption(y.attach));
        if (x.type != y.type)
            changes.push_back(name + (y.type == LightType::Directional ? " directional: L = (d, 0), one l everywhere"
                                                                       : " a point: l = (L − p)/‖L − p‖"));
    }
}

std::string on_off(const char* what, bool on) { return std::string(what) + (on ? " on" : " off"); }

}  // namespace

std::string mode_caption(const LabState& a, const LabState& b) {
    std::vector<std::string> changes;
    if (a.shading != b.shading) changes.push_back(shading_caption(b.shading));
    if (a.lighting != b.lighting)
        changes.push_back(b.lighting == Lighting::Phong ? "Phong lighting: S = (r·v)^α"
                                                        : "Blinn-Phong lighting: S = (n·h)^α′");
    if (a.blinn_match != b.blinn_match)
        changes.push_back(b.blinn_match ? "α′ = 4α: Blinn-Phong matches Phong" : "α′ set on its own");
    if (a.viewer != b.viewer)
        changes.push_back(b.viewer == Viewer::Infinite ? "Infinite viewer: one v for the whole frame"
                                                       : "Local viewer: v = (e − p)/‖e − p‖ at each point");
    if (a.space != b.space) changes.push_back(space_caption(b.space));
    if (a.normal_transform != b.normal_transform) changes.push_back(normal_transform_caption(b.normal_transform));
    light_captions(a, b, changes);
    const Overlays &x = a.show, &y = b.show;
    if (x.gizmos != y.gizmos) changes.push_back(on_off("Arrows at the pick", y.gizmos));
    if (x.tangent_frame != y.tangent_frame)
        changes.push_back(on_off("Tangent frame T, B, N at the pick", y.tangent_frame));
    if (x.normals != y.normals) changes.push_back(on_off("Normal hedgehog", y.normals));
    if (x.view_vectors != y.view_vectors) changes.push_back(on_off("v hedgehog", y.view_vectors));
    if (x.heatmap != y.heatmap) changes.push_back(on_off("Angle-error heatmap", y.heatmap));
    if (a.compare.what != b.compare.what || (b.compare.what == Compare::Shading && a.compare.three != b.compare.three))
        changes.push_back(compare_caption(b));
    if (x.observer != y.observer)
        changes.push_back(y.observer ? "Watching from the side: the eye is drawn" : "Back to the eye's own view");
    if (x.lobe_plot != y.lobe_plot) changes.push_back(on_off("Specular lobe plot", y.lobe_plot));
    if (x.code != y.code) changes.push_back(on_off("Code pane", y.code));
    if (a.mistake.unnormalized_halfway != b.mistake.unnormalized_halfway)
        changes.push_back(b.mistake.unnormalized_halfway ? "Mistake: h = ½(l+v), not normalised"
                                                         : "h normalised again");
    if (a.mistake.no_renormalize != b.mistake.no_renormalize)
        changes.push_back(b.mistake.no_renormalize ? "Mistake: the normal is not renormalised per pixel"
                                                   : "Normal renormalised per pixel again");
    std::string caption;
    for (const std::string& c : changes) caption += (caption.empty() ? "" : "  ·  ") + c;
    return caption;
}

void caption_changes(const LabState& before, const LabState& after, UiState& ui) {
    std::string text = mode_caption(before, after);
    if (text.empty()) return;
    ui.caption = {std::move(text), kCaptionSeconds};
}

void draw_mode_caption(UiState& ui, const FrameInfo& info, const UiFonts& fonts) {
    if (ui.caption.seconds_left <= 0.0f) return;
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    ImFont* font = fonts.heading2;
    const float points = 1.0f / info.pixels_per_point, ui_scale = design_scale(fonts.text->FontSize);
    const Rect view = info.view_rect();
    const float width = view.size().x * points - 24.0f * ui_scale;
    const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, width, ui.caption.text.c_str());
    const float pad = 8.0f * ui_scale;
    const ImVec2 at(view.centre().x * points - 0.5f * size.x, view.min.y * points + 44.0f * ui_scale);
    const float alpha = std::clamp(ui.caption.seconds_left / kFadeSeconds, 0.0f, 1.0f);
    const ImVec4 box = palette().view.box, text = palette().view.box_text;
    list->AddRectFilled(ImVec2(at.x - pad, at.y - pad), ImVec2(at.x + size.x + pad, at.y + size.y + pad),
                        ImGui::ColorConvertFloat4ToU32(ImVec4(box.x, box.y, box.z, box.w * alpha)), 6.0f * ui_scale);
    list->AddText(font, font->FontSize, at, ImGui::ColorConvertFloat4ToU32(ImVec4(text.x, text.y, text.z, alpha)),
                  ui.caption.text.c_str(), nullptr, width);
    ui.caption.seconds_left -= ImGui::GetIO().DeltaTime;
}

}  // namespace shadelab
