#include "ui/picture_renderer.h"

namespace shadelab {

namespace {
constexpr int kSettleFrames = 3;  // ImGui sizes auto-fitting windows over the first frames
}

PictureRenderer::PictureRenderer(glm::ivec2 size, float ui_scale, Theme theme,
                                 const std::filesystem::path& shader_directory)
    : previous_(ImGui::GetCurrentContext()), framebuffer_(size), imgui_(ui_scale, theme), view_(shader_directory) {
    ImGui::SetCurrentContext(previous_);
}

Image PictureRenderer::render(LabState state, const UiState& ui, SidePane* side_pane) {
    ImGuiContext* const previous = ImGui::GetCurrentContext();
    imgui_.make_current();
    view_.ui = ui;
    view_.ui.caption = {};
    view_.ui.show_help = false;
    view_.ui.keys_pressed.clear();
    view_.ui.drag = Drag::None;
    view_.ui.step_request = 0;
    view_.side_pane = side_pane;
    const glm::ivec2 size = framebuffer_.size();
    ImGuiIO& io = ImGui::GetIO();
    for (int frame = 0; frame < kSettleFrames; ++frame) {
        io.DisplaySize = ImVec2(float(size.x), float(size.y));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.DeltaTime = 1.0f / 60.0f;
        imgui_.new_frame();
        view_.frame(state, size, imgui_.fonts(), framebuffer_.id());
        imgui_.render(view_.panel_backdrop());
    }
    Image image = framebuffer_.read_pixels();
    view_.side_pane = nullptr;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ImGui::SetCurrentContext(previous);
    return image;
}

}  // namespace shadelab
