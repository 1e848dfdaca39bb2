#include "platform/headless_lab.h"

#include "render/renderer.h"
#include "render/shader_program.h"

namespace shadelab {

std::unique_ptr<HeadlessLab> HeadlessLab::create(glm::ivec2 size, const std::filesystem::path& shader_directory,
                                                 std::string& error, Look look) {
    std::unique_ptr<HeadlessLab> lab(new HeadlessLab);
    lab->context_ = HeadlessContext::create(size, error);
    if (!lab->context_) return nullptr;
    lab->imgui_ = std::make_unique<ImGuiSession>(look.ui_scale.value_or(output_ui_scale(size)), look.theme);
    try {
        lab->view_ = std::make_unique<LabView>(shader_directory);
    } catch (const ShaderError& e) {
        error = e.what();
        return nullptr;
    }
    lab->view_->ui.theme = look.theme;
    lab->view_->ui.antialiasing = look.antialiasing;
    return lab;
}

Image HeadlessLab::frame(LabState& state) {
    const glm::ivec2 size = context_->size();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(size.x), float(size.y));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = 1.0f / 60.0f;  // a fixed clock: frames do not depend on how fast they ran
    imgui_->new_frame();
    view_->frame(state, size, imgui_->fonts());
    imgui_->render(view_->panel_backdrop());
    return Renderer::read_pixels(size);
}

LessonPlayer& HeadlessLab::open_lesson(Lesson lesson, const LessonOptions& options, LabState& state) {
    lesson_.reset();
    lesson_ = std::make_unique<LessonSession>(*view_, std::move(lesson), options, state);
    return lesson_->player();
}

Image HeadlessLab::settled_frame(LabState& state) {
    frame(state);
    frame(state);
    return frame(state);
}

}  // namespace shadelab
