// The lesson player as the student sees it, docked at the left of the 3D view: the lesson's
// title, the step strip (passed steps ticked, any step one click away), the step's Markdown text,
// its check (a task that says which condition does not hold yet and why, or a question whose
// answers explain themselves), "reset this step", and the teacher's notes when asked for.
// Arrow keys and page up/down (a presenter remote) move between steps (ui.step_request); past
// the last step comes the next lesson of the folder, and a list offers all of them. When the lesson
// file changes on disk it is loaded again and the step shown anew (a teacher edits it in an
// editor); a version that does not load leaves the last good one, with its FILE:LINE:COLUMN error.
#pragma once
#include "lessons/lesson_player.h"
#include "lessons/lesson_shelf.h"
#include "ui/side_pane.h"

#include <memory>

namespace shadelab {

struct LessonOptions {
    std::optional<std::filesystem::path> progress_file;  // nullopt: nothing is saved
    std::optional<std::size_t> step;                     // from 0; nullopt: where the student left off
    bool teacher_notes = false;
};

class LessonPane : public SidePane {
public:
    // Shows the starting step: state becomes that step's state.
    LessonPane(Lesson lesson, const LessonOptions& options, LabState& state);

    LessonPlayer& player() { return *player_; }

    void update(LabState& state, UiState& ui) override;
    void observe(const LabState& state, const FrameInfo& info) override {
        player_->update_task(state, info.readouts());
    }
    void draw(LabState& state, UiState& ui, const FrameInfo& info, const UiFonts& fonts) override;
    float width_in_points() const override { return 390.0f; }
    // Whether the lesson file changed on disk since it was last loaded (the next update loads it).
    bool source_changed() const;
    // Why the lesson file as it is on disk does not load (empty when it does); the pane shows it.
    const std::string& reload_error() const { return reload_error_; }

private:
    void open(const std::filesystem::path& file, LabState& state);  // another lesson, where it was left
    void lesson_chooser(LabState& state);
    void reload_if_changed(LabState& state, UiState& ui);
    const ShelfEntry* next_lesson() const;
    // Points the panel at what the current step is about: its highlight and what its task checks.
    void show_step(UiState& ui) const;

    std::unique_ptr<LessonPlayer> player_;
    LessonOptions options_;
    std::vector<ShelfEntry> shelf_;                               // the lessons in the same folder
    std::string open_error_;                                      // the last lesson that failed to open, and why
    std::optional<std::filesystem::file_time_type> source_time_;  // the lesson file's, when it was loaded
    std::string reload_error_;  // why the file as it is now does not load (the last good version is shown)
    bool show_hint_ = false;
    std::size_t drawn_step_ = 0;  // a new step starts scrolled to the top
};

}  // namespace shadelab
