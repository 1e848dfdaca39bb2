// The lesson player as the student sees it, docked at the left of the 3D view: the lesson's
// title, the step strip (passed steps ticked, any step one click away), the step's Markdown text,
// its check (a task that says which condition does not hold yet and why, or a question whose
// answers explain themselves), "reset this step", and the teacher's notes when asked for.
// Arrow keys and page up/down (a presenter remote) move between steps (ui.step_request).
#pragma once
#include "lessons/lesson_player.h"
#include "ui/side_pane.h"

namespace shadelab {

class LessonPane : public SidePane {
public:
    LessonPane(LessonPlayer& player, bool teacher_notes) : player_(player), teacher_notes_(teacher_notes) {}

    void update(LabState& state, UiState& ui) override;
    void observe(const LabState& state, const FrameInfo& info) override { player_.update_task(state, info.readout); }
    void draw(LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts) override;
    float width_in_points() const override { return 390.0f; }

private:
    LessonPlayer& player_;
    bool teacher_notes_;
    bool show_hint_ = false;
    std::size_t drawn_step_ = 0;   // a new step starts scrolled to the top
};

}  // namespace shadelab
