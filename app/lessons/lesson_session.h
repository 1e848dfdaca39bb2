// A lesson open in the lab: its player, and its pane attached to the LabView as the side pane.
// The window and the headless lab (screenshots, scripts) open lessons the same way.
#pragma once
#include "lessons/lesson_pane.h"
#include "lessons/lesson_player.h"
#include "ui/lab_view.h"

#include <cstddef>
#include <filesystem>
#include <optional>

namespace shadelab {

struct LessonOptions {
    std::optional<std::filesystem::path> progress_file;   // nullopt: nothing is saved
    std::optional<std::size_t> step;                      // from 0; nullopt: where the student left off
    bool teacher_notes = false;
};

class LessonSession {
public:
    // Shows the starting step: state becomes that step's state.
    LessonSession(LabView& view, Lesson lesson, const LessonOptions& options, LabState& state);
    ~LessonSession() { view_.side_pane = nullptr; }
    LessonSession(const LessonSession&) = delete;
    LessonSession& operator=(const LessonSession&) = delete;

    LessonPlayer& player() { return player_; }

private:
    LabView& view_;
    LessonPlayer player_;
    LessonPane pane_;
};

}  // namespace shadelab
