// The Dear ImGui context of the lab: fonts (DejaVu, with the Greek letters and maths signs the
// lessons use), the style, and the OpenGL3 renderer backend. The platform (window or headless)
// fills ImGui's IO (display size, time, input) before each new_frame().
#pragma once
#include <imgui.h>

namespace shadelab {

struct UiFonts {
    ImFont* text = nullptr;   // DejaVu Sans
    ImFont* mono = nullptr;   // DejaVu Sans Mono, for numbers that line up
};

class ImGuiSession {
public:
    // Needs a current OpenGL 3.3 context. ui_scale multiplies fonts and sizes (HiDPI, projector).
    explicit ImGuiSession(float ui_scale = 1.0f);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;

    void new_frame();   // after the platform has set io.DisplaySize, io.DeltaTime and the input
    void render();      // ImGui::Render and draw it into the current framebuffer

    const UiFonts& fonts() const { return fonts_; }
    float ui_scale() const { return ui_scale_; }

private:
    UiFonts fonts_;
    float ui_scale_;
};

}  // namespace shadelab
