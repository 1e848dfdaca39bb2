#include "lessons/lesson_session.h"

namespace shadelab {

LessonSession::LessonSession(LabView& view, Lesson lesson, const LessonOptions& options, LabState& state)
    : view_(view), player_(std::move(lesson), options.progress_file), pane_(player_, options.teacher_notes) {
    player_.go_to(options.step.value_or(player_.resume_step()), state);
    view_.side_pane = &pane_;
    view_.ui.highlight = player_.current().highlight;
}

}  // namespace shadelab
