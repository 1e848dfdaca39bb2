#include "ui/theme.h"

#include <algorithm>

namespace shadelab {

namespace {

// The Okabe-Ito colours (Okabe and Ito, "Color Universal Design", 2008), sRGB as the shaders
// write them.
constexpr glm::vec3 kOrange{0.902f, 0.624f, 0.0f}, kSkyBlue{0.337f, 0.706f, 0.914f}, kBluishGreen{0.0f, 0.620f, 0.451f},
    kYellow{0.941f, 0.894f, 0.259f}, kBlue{0.0f, 0.447f, 0.698f}, kVermillion{0.835f, 0.369f, 0.0f},
    kReddishPurple{0.800f, 0.475f, 0.655f};
constexpr glm::vec3 kOutline{0.04f, 0.04f, 0.05f};

const ViewColors kDarkView{
    .background = LabState{}.background,
    .outline = kOutline,
    .label_halo = glm::vec3(0.0f),
    .divider = glm::vec3(0.94f),
    .vectors = {glm::vec3(1.0f), kYellow, kSkyBlue, kReddishPurple, glm::vec3(0.0f, 0.74f, 0.54f), kOrange, kVermillion,
                glm::vec3(0.35f, 0.55f, 1.0f)},
    .box = ImVec4(0.08f, 0.086f, 0.10f, 0.80f),
    .box_text = ImVec4(0.92f, 0.92f, 0.92f, 1.0f),
    .box_border = ImVec4(0, 0, 0, 0),
};
const ViewColors kLightView{
    .background = glm::vec3(1.0f),
    .outline = kOutline,
    .label_halo = glm::vec3(1.0f),
    .divider = glm::vec3(0.15f),
    .vectors = {glm::vec3(0.10f), kVermillion, kBlue, glm::vec3(0.67f, 0.27f, 0.50f), kBluishGreen, kOrange,
                glm::vec3(0.75f, 0.10f, 0.10f), glm::vec3(0.20f, 0.20f, 0.60f)},
    .box = ImVec4(1.0f, 1.0f, 1.0f, 0.88f),
    .box_text = ImVec4(0.08f, 0.08f, 0.10f, 1.0f),
    .box_border = ImVec4(0.55f, 0.55f, 0.58f, 1.0f),
};
const ViewColors kHighContrastView{
    .background = LabState{}.background,
    .outline = glm::vec3(0.0f),
    .label_halo = glm::vec3(0.0f),
    .divider = glm::vec3(1.0f),
    .vectors = kDarkView.vectors,
    .box = ImVec4(0.0f, 0.0f, 0.0f, 0.88f),
    .box_text = ImVec4(1.0f, 1.0f, 1.0f, 1.0f),
    .box_border = ImVec4(1.0f, 1.0f, 1.0f, 0.75f),
};

const Palette kDarkPalette{
    .note = ImVec4(0.70f, 0.72f, 0.76f, 1.0f),
    .warning = ImVec4(1.0f, 0.75f, 0.3f, 1.0f),
    .warning_background = ImVec4(0.35f, 0.24f, 0.055f, 0.59f),
    .pass = ImVec4(0.45f, 0.85f, 0.45f, 1.0f),
    .fail = ImVec4(1.0f, 0.55f, 0.45f, 1.0f),
    .highlight = ImVec4(1.0f, 0.80f, 0.16f, 1.0f),
    .current_step = ImVec4(0.26f, 0.59f, 0.98f, 1.0f),
    .view = kDarkView,
};
const Palette kLightPalette{
    .note = ImVec4(0.30f, 0.32f, 0.36f, 1.0f),
    .warning = ImVec4(0.60f, 0.33f, 0.0f, 1.0f),
    .warning_background = ImVec4(1.0f, 0.92f, 0.72f, 1.0f),
    .pass = ImVec4(0.05f, 0.48f, 0.12f, 1.0f),
    .fail = ImVec4(0.75f, 0.16f, 0.08f, 1.0f),
    .highlight = ImVec4(0.90f, 0.45f, 0.0f, 1.0f),
    .current_step = ImVec4(0.26f, 0.59f, 0.98f, 1.0f),
    .view = kLightView,
};
const Palette kHighContrastPalette{
    .note = ImVec4(0.93f, 0.93f, 0.93f, 1.0f),
    .warning = ImVec4(1.0f, 0.82f, 0.2f, 1.0f),
    .warning_background = ImVec4(0.35f, 0.24f, 0.0f, 1.0f),
    .pass = ImVec4(0.35f, 1.0f, 0.35f, 1.0f),
    .fail = ImVec4(1.0f, 0.45f, 0.4f, 1.0f),
    .highlight = ImVec4(1.0f, 0.95f, 0.0f, 1.0f),
    .current_step = ImVec4(0.0f, 0.45f, 1.0f, 1.0f),
    .view = kHighContrastView,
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
    c[ImGuiCol_CheckMark] = ImVec4(1.0f, 0.9f, 0.1f, 1);
    // The slider's value is printed over its grab: a dark blue grab keeps the white digits readable.
    c[ImGuiCol_SliderGrab] = ImVec4(0.0f, 0.30f, 0.75f, 1);
    c[ImGuiCol_SliderGrabActive] = ImVec4(0.0f, 0.40f, 0.90f, 1);
    c[ImGuiCol_Separator] = ImVec4(1, 1, 1, 0.6f);
    c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.10f);
    style.WindowBorderSize = 1.0f;
    style.FrameBorderSize = 1.0f;
}

void light_colors(ImGuiStyle& style) {
    ImGui::StyleColorsLight(&style);
    ImVec4* c = style.Colors;
    c[ImGuiCol_WindowBg] = ImVec4(0.97f, 0.97f, 0.97f, 0.97f);
    c[ImGuiCol_TextDisabled] = ImVec4(0.40f, 0.40f, 0.42f, 1.0f);
    style.WindowBorderSize = 1.0f;
}

// ImGui's style for the theme, its sizes multiplied by ui_scale.
void apply_theme(Theme theme, float ui_scale) {
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    ImGui::StyleColorsDark(&style);
    style.WindowRounding = 4.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 0.0f;
    style.FramePadding = ImVec2(6, 3);
    style.ItemSpacing = ImVec2(8, 5);
    style.Colors[ImGuiCol_WindowBg].w = 0.96f;
    if (theme == Theme::HighContrast) high_contrast_colors(style);
    if (theme == Theme::Light) light_colors(style);
    style.ScaleAllSizes(ui_scale);
}

}  // namespace

const std::vector<std::string>& theme_names() {
    static const std::vector<std::string> names{"dark", "light", "high-contrast"};
    return names;
}

std::optional<Theme> parse_theme(const std::string& word) {
    const std::vector<std::string>& names = theme_names();
    const auto at = std::find(names.begin(), names.end(), word);
    if (at == names.end()) return std::nullopt;
    return Theme(at - names.begin());
}

float output_ui_scale(glm::ivec2 output_size) {
    const float proportion = std::min(float(output_size.x) / 1280.0f, float(output_size.y) / 720.0f);
    return std::clamp(proportion, 1.0f, 4.0f);
}

const Palette& theme_palette(Theme theme) {
    switch (theme) {
        case Theme::Dark: break;
        case Theme::Light: return kLightPalette;
        case Theme::HighContrast: return kHighContrastPalette;
    }
    return kDarkPalette;
}

static ThemeInUse* theme_in_use() { return static_cast<ThemeInUse*>(ImGui::GetIO().UserData); }

void switch_theme(Theme theme) {
    ThemeInUse* in_use = theme_in_use();
    if (!in_use) return;
    in_use->theme = theme;
    in_use->palette = theme_palette(theme);
    apply_theme(theme, in_use->ui_scale);
}

Theme current_theme() { return theme_in_use() ? theme_in_use()->theme : Theme::Dark; }

const Palette& palette() { return theme_in_use() ? theme_in_use()->palette : theme_palette(Theme::Dark); }

glm::vec3 view_background(const LabState& state, const Palette& palette) {
    return state.background == LabState{}.background ? palette.view.background : state.background;
}

}  // namespace shadelab
