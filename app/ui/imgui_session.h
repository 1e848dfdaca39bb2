// The Dear ImGui context of the lab: fonts (DejaVu, with the Greek letters and maths signs the
// lessons use), the style, and the OpenGL3 renderer backend. The platform (window or headless)
// fills ImGui's IO (display size, time, input) before each new_frame().
#pragma once
#include "ui/panel_cache.h"
#include "ui/theme.h"

#include <imgui.h>

namespace shadelab {

// The text font's size in pixels at UI scale 1 (the mono font's is a little smaller). Sizes in
// points are designed for it: multiplied by design_scale(the font's size), they follow the UI scale.
constexpr float kDesignFontSize = 15.0f;
constexpr float kDesignMonoFontSize = 14.0f;
inline float design_scale(float font_size) { return font_size / kDesignFontSize; }

// Every font has the same glyphs (Latin, Greek, maths). text is the first font loaded, so it is
// ImGui's default; the others are for lesson text (markdown_view.h).
struct UiFonts {
    ImFont* text = nullptr;         // DejaVu Sans
    ImFont* mono = nullptr;         // DejaVu Sans Mono, for numbers that line up and code
    ImFont* bold = nullptr;         // DejaVu Sans Bold: **strong**, third-level headings
    ImFont* italic = nullptr;       // DejaVu Sans Oblique: *emphasis* (regular if fonts-dejavu-extra is missing)
    ImFont* bold_italic = nullptr;  // DejaVu Sans Bold Oblique: ***both*** (bold if missing)
    ImFont* heading = nullptr;      // DejaVu Sans Bold at 1.35x: # headings
    ImFont* heading2 = nullptr;     // DejaVu Sans Bold at 1.15x: ## headings
};

// Each session is its own ImGui context, made current when it is created: a second window has
// its own (platform/notes_window.h), and so has an export drawn at another size, with fonts of that
// size, made current around its frames. make_current() switches to it.
class ImGuiSession {
public:
    // Needs a current OpenGL 3.3 context. ui_scale multiplies fonts and sizes (HiDPI, projector).
    explicit ImGuiSession(float ui_scale = 1.0f, Theme theme = Theme::Dark);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;

    void make_current() const { ImGui::SetCurrentContext(context_); }
    void new_frame();  // after the platform has set io.DisplaySize, io.DeltaTime and the input
    // ImGui::Render and draw it into the current framebuffer; with what the frame drew under the
    // panel (LabView::panel_backdrop), an unchanged panel is copied from its last pixels.
    void render(const PanelBackdrop* backdrop = nullptr);

    const UiFonts& fonts() const { return fonts_; }
    float ui_scale() const { return theme_.ui_scale; }

private:
    ImGuiContext* context_ = nullptr;
    UiFonts fonts_;
    ThemeInUse theme_;  // found by palette() and switch_theme() through io.UserData
    PanelCache panel_cache_;
};

}  // namespace shadelab
