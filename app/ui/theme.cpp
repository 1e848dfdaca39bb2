#include "ui/theme.h"

namespace shadelab {

namespace {

const Palette kDarkPalette{
    .note = ImVec4(0.70f, 0.72f, 0.76f, 1.0f),
    .warning = ImVec4(1.0f, 0.75f, 0.3f, 1.0f),
    .pass = ImVec4(0.45f, 0.85f, 0.45f, 1.0f),
    .fail = ImVec4(1.0f, 0.55f, 0.45f, 1.0f),
    .highlight = ImVec4(1.0f, 0.80f, 0.16f, 1.0f),
    .current_step = ImVec4(0.26f, 0.59f, 0.98f, 1.0f),
};
const Palette kHighContrastPalette{
    .note = ImVec4(0.93f, 0.93f, 0.93f, 1.0f),
    .warning = ImVec4(1.0f, 0.82f, 0.2f, 1.0f),
    .pass = ImVec4(0.35f, 1.0f, 0.35f, 1.0f),
    .fail = ImVec4(1.0f, 0.45f, 0.4f, 1.0f),
    .highlight = ImVec4(1.0f, 0.95f, 0.0f, 1.0f),
    .current_step = ImVec4(0.0f, 0.45f, 1.0f, 1.0f),
};

void high_contrast_colors(ImGuiStyle& style) {
    ImVec4* c = style.Colors;
    c[ImGuiCol_Text] = ImVec4(1, 1, 1, 1);
    c[ImGuiCol_TextDisabled] = ImVec4(0.85f, 0.85f, 0.85f, 1);
    c[ImGuiCol_WindowBg] = c[ImGuiCol_ChildBg] = c[ImGuiCol_PopupBg] = ImVec4(0, 0, 0, 1);
    c[ImGuiCol_Border] = ImVec4(1, 1, 1, 0.75f);
    c[ImGuiCol_FrameBg] = ImVec4(0.16f, 0.16f, 0.20f, 1);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.25f, 0.25f, 0.35f, 1);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.30f, 0.30f, 0.45f, 1);
    c[ImGuiCol_Header] = ImVec4(0.0f, 0.30f, 0.75f, 1);
    c[ImGuiCol_HeaderHovered] = ImVec4(0.0f, 0.40f, 0.90f, 1);
    c[ImGuiCol_HeaderActive] = ImVec4(0.0f, 0.45f, 1.0f, 1);
    c[ImGuiCol_Button] = ImVec4(0.18f, 0.18f, 0.24f, 1);
    c[ImGuiCol_ButtonHovered] = ImVec4(0.0f, 0.40f, 0.90f, 1);
    c[ImGuiCol_ButtonActive] = ImVec4(0.0f, 0.45f, 1.0f, 1);
    c[ImGuiCol_CheckMark] = c[ImGuiCol_SliderGrab] = c[ImGuiCol_SliderGrabActive] = ImVec4(1.0f, 0.9f, 0.1f, 1);
    c[ImGuiCol_Separator] = ImVec4(1, 1, 1, 0.6f);
    c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.10f);
    style.WindowBorderSize = 1.0f;
    style.FrameBorderSize = 1.0f;
}

}  // namespace

void apply_theme(Theme theme, float ui_scale) {
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 4.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 0.0f;
    style.FramePadding = ImVec2(6, 3);
    style.ItemSpacing = ImVec2(8, 5);
    style.Colors[ImGuiCol_WindowBg].w = 0.96f;
    if (theme == Theme::HighContrast) high_contrast_colors(style);
    style.ScaleAllSizes(ui_scale);
}

const Palette& theme_palette(Theme theme) { return theme == Theme::HighContrast ? kHighContrastPalette : kDarkPalette; }

const Palette& palette() {
    const void* session_palette = ImGui::GetIO().UserData;
    return session_palette ? *static_cast<const Palette*>(session_palette) : theme_palette(Theme::Dark);
}

}  // namespace shadelab
