// A lesson open in the lab: its pane (which owns the player) attached to the LabView as the side
// pane, and detached again at the end.
// The window and the headless lab (screenshots, scripts) open lessons the same way.
#pragma once
#include "lessons/lesson_player.h"
#include "ui/lab_view.h"
#include "ui/lesson_pane.h"

#include <cstddef>
#include <filesystem>
#include <optional>

namespace shadelab {

class LessonSession {
public:
    // Shows the starting step: state becomes that step's state.
    LessonSession(LabView& view, Lesson lesson, const LessonOptions& options, LabState& state);
    ~LessonSession() { view_.side_pane = nullptr; }
    LessonSession(const LessonSession&) = delete;
    LessonSession& operator=(const LessonSession&) = delete;

    LessonPlayer& player() { return pane_.player(); }  // the lesson shown now (the student may switch)
    bool lesson_file_changed() const { return pane_.source_changed(); }  // the next frame reloads it

private:
    LabView& view_;
    LessonPane pane_;
};

}  // namespace shadelab
