// The look of the lab: the everyday dark theme, a light one for slides and print (white behind
// the surface, dark outlined arrows, black text), and a high-contrast one for a projector at the
// back of a classroom (pure black behind pure white text, bright frames and accents). The palette
// holds the colours the lab chooses itself, in the panels and in the 3D view, so they follow the
// theme too. The vector colours are the Okabe-Ito set, which colour-blind viewers tell apart.
#pragma once
#include "core/lab_state.h"

#include <array>
#include <glm/glm.hpp>
#include <imgui.h>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

enum class Theme { Dark, Light, HighContrast };

// "dark", "light", "high-contrast": the words of --theme, in the order of the enum.
const std::vector<std::string>& theme_names();
std::optional<Theme> parse_theme(const std::string& word);

// The colours of the 3D view and of what is drawn over it (linear RGB, as the shaders write it).
struct ViewColors {
    glm::vec3 background;              // behind the surface, unless the state sets its own
    glm::vec3 outline;                 // around arrows and markers: reads on any background
    glm::vec3 label_halo;              // around the labels' text, the other way from their colours
    glm::vec3 divider;                 // the split view's divider
    std::array<glm::vec3, 8> vectors;  // n, l, v, r, h, the correct normal beside a wrong one, T, B
    ImVec4 box;                        // behind the legend, captions and numbers in the view
    ImVec4 box_text;
    ImVec4 box_border;  // alpha 0: none
};

struct Palette {
    ImVec4 note;                // explanations, hints
    ImVec4 warning;             // amber: what is wrong or unusual
    ImVec4 warning_background;  // behind a warning box
    ImVec4 pass;                // a check that holds
    ImVec4 fail;                // a check that does not hold yet
    ImVec4 highlight;           // the controls a lesson step points at
    ImVec4 current_step;        // the step shown, in the lesson's step strip
    ViewColors view;
};

// How the lab looks: the theme, the UI scale (fonts and sizes; the window multiplies in the
// monitor's content scale) and whether the view is antialiased.
struct Look {
    std::optional<float> ui_scale;  // nullopt: 1 in the window, the output's own headless (output_ui_scale)
    Theme theme = Theme::Dark;
    bool antialiasing = true;
};
constexpr float kPresenterUiScale = 1.5f;  // --present: readable from the back row

// The UI scale of a picture without --ui-scale: it keeps the proportions a 1280x720 picture has
// at UI scale 1 (so a 3840x2160 render is scale 3), never below 1 (smaller text stops reading),
// at most 4.
float output_ui_scale(glm::ivec2 output_size);

const Palette& theme_palette(Theme theme);

// The theme of an ImGui context, kept by its ImGuiSession (imgui_session.h) in io.UserData.
struct ThemeInUse {
    Theme theme = Theme::Dark;
    float ui_scale = 1.0f;
    Palette palette = theme_palette(Theme::Dark);
};

// Restyles the current ImGui context (sizes multiplied by its UI scale) and its palette.
void switch_theme(Theme theme);
Theme current_theme();
// The palette of the current ImGui context's theme; without a session, the dark theme's.
const Palette& palette();

// What the view is cleared to: the state's background, or the theme's while the state keeps the
// default one (so the light theme is white behind the surface unless a background is set).
glm::vec3 view_background(const LabState& state, const Palette& palette);

}  // namespace shadelab
