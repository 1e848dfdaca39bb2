#include "ui/lesson_session.h"

namespace shadelab {

LessonSession::LessonSession(LabView& view, Lesson lesson, const LessonOptions& options, LabState& state)
    : view_(view), pane_(std::move(lesson), options, state) {
    view_.side_pane = &pane_;
    view_.ui.highlight = player().current().highlight;
    view_.ui.code.highlight = player().current().code_highlight;
}

}  // namespace shadelab
