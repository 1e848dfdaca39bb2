// The whole lab without a display: an OSMesa context, Dear ImGui and the same LabView the window
// uses, so `render --ui` and scripted screenshots show exactly what the window shows.
#pragma once
#include "core/image.h"
#include "platform/headless_context.h"
#include "ui/imgui_session.h"
#include "ui/lab_view.h"
#include "ui/lesson_session.h"

#include <memory>

namespace shadelab {

class HeadlessLab {
public:
    // nullptr and the message when no GL context can be made or a shader does not compile. Without
    // a UI scale in look, the one that keeps a 1280x720 picture's proportions at size (theme.h).
    static std::unique_ptr<HeadlessLab> create(glm::ivec2 size, const std::filesystem::path& shader_directory,
                                               std::string& error, Look look = {});

    // Runs one frame (input already in ImGui's IO) and returns its pixels.
    Image frame(LabState& state);
    // Runs frames until ImGui's layout has settled (auto-sized windows take two) and returns the last.
    Image settled_frame(LabState& state);

    LabView& view() { return *view_; }

    // Opens a lesson in the side pane (replacing any open one); state becomes its starting step's.
    LessonPlayer& open_lesson(Lesson lesson, const LessonOptions& options, LabState& state);
    LessonPlayer* lesson() { return lesson_ ? &lesson_->player() : nullptr; }

private:
    HeadlessLab() = default;
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<ImGuiSession> imgui_;
    std::unique_ptr<LabView> view_;
    std::unique_ptr<LessonSession> lesson_;
};

}  // namespace shadelab
