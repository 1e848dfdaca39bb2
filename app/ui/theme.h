// The look of the panels: the everyday dark theme, and a high-contrast one for a projector at the
// back of a classroom (pure black behind pure white text, bright frames and accents). The palette
// holds the few colours the panels choose themselves, so they follow the theme too.
#pragma once
#include <imgui.h>

namespace shadelab {

enum class Theme { Dark, HighContrast };

struct Palette {
    ImVec4 note;          // explanations, hints
    ImVec4 warning;       // amber: what is wrong or unusual
    ImVec4 pass;          // a check that holds
    ImVec4 fail;          // a check that does not hold yet
    ImVec4 highlight;     // the controls a lesson step points at
    ImVec4 current_step;  // the step shown, in the lesson's step strip
};

// How the panels look: the theme and the UI scale (fonts and sizes; the window multiplies in
// the monitor's content scale).
struct Look {
    float ui_scale = 1.0f;
    Theme theme = Theme::Dark;
};
constexpr float kPresenterUiScale = 1.5f;  // --present: readable from the back row

// Sets ImGui's style for the theme, its sizes multiplied by ui_scale.
void apply_theme(Theme theme, float ui_scale);
const Palette& theme_palette(Theme theme);

// The palette of the current ImGui context's theme: the ImGuiSession keeps it in io.UserData
// (imgui_session.h). Without a session, the dark theme's.
const Palette& palette();

}  // namespace shadelab
