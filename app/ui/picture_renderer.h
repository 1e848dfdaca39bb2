// The lab drawn offscreen at any size, in the current GL context, through the same LabView::frame
// the window and `render` use: its own ImGui context with fonts at the picture's UI scale, its
// own LabView and a framebuffer of the picture's size. So a 3840x2160 export from a 1440x900
// window has labels, legends and lines drawn for 3840x2160, not the window's pixels stretched.
#pragma once
#include "render/offscreen_framebuffer.h"
#include "ui/imgui_session.h"
#include "ui/lab_view.h"

#include <filesystem>

namespace shadelab {

class PictureRenderer {
public:
    // Throws ShaderError (a shader does not compile) or std::runtime_error (no such framebuffer).
    // The ImGui context current before stays current.
    PictureRenderer(glm::ivec2 size, float ui_scale, Theme theme, const std::filesystem::path& shader_directory);

    // The settled frame of state as ui shows it (its panels, theme, antialiasing, framing, with
    // side_pane at the left if given), without ui's caption, help or input. Restores the ImGui
    // context and binds the default framebuffer again.
    Image render(LabState state, const UiState& ui, SidePane* side_pane);

    const FrameInfo& info() const { return view_.info(); }
    glm::ivec2 size() const { return framebuffer_.size(); }

private:
    ImGuiContext* const previous_;  // current when this was made: first, so it is read before imgui_ exists
    OffscreenFramebuffer framebuffer_;
    ImGuiSession imgui_;
    LabView view_;
};

}  // namespace shadelab
