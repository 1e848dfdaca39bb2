// The lesson a student is working through, without any drawing: the current step (applied to the
// lab state), "reset this step", the step's check (a task evaluated against the state and the
// readout every frame, or the chosen answer of a question), and the progress, saved as it changes.
// The lesson pane (ui/lesson_pane.h) draws it; scripts drive it directly.
#pragma once
#include "lessons/check.h"
#include "lessons/lesson.h"
#include "lessons/progress.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace shadelab {

class LessonPlayer {
public:
    // progress_file: where progress is loaded from and saved to; nullopt saves nothing (scripts,
    // screenshots). A problem reading it is never fatal: progress_notice() says what was kept, and
    // the file is rewritten with the valid entries at once (its old self kept aside, progress.h).
    LessonPlayer(Lesson lesson, std::optional<std::filesystem::path> progress_file);

    const Lesson& lesson() const { return lesson_; }
    std::size_t step() const { return step_; }  // from 0
    std::size_t step_count() const { return lesson_.steps.size(); }
    const Step& current() const { return lesson_.steps[step_]; }
    // Where the student left off last time (0 for a new lesson).
    std::size_t resume_step() const;

    // Goes to a step (clamped to the lesson) and replaces the state with that step's own state
    // (each step is self-contained, lesson.h). Going to the step already shown resets it.
    void go_to(std::size_t step, LabState& state);
    void next(LabState& state) { go_to(step_ + 1, state); }
    void previous(LabState& state) { go_to(step_ == 0 ? 0 : step_ - 1, state); }
    void reset_step(LabState& state) { go_to(step_, state); }

    // A task: re-evaluated every frame against what the student sees. The first time it passes,
    // the step is marked passed (and saved); it stays passed after the student moves on.
    // nullptr when the current step has no task (no check, or a question).
    const CheckResult* update_task(const LabState& state, const PickReadouts& readouts);
    const CheckResult* task_result() const { return task_result_ ? &*task_result_ : nullptr; }

    // A question: choosing a correct answer marks the step passed. Throws std::out_of_range for an
    // index past the answers, std::logic_error when the current step has no question.
    QuestionResult answer(std::size_t index);
    std::optional<std::size_t> chosen_answer() const { return chosen_answer_; }

    bool passed(std::size_t step) const;
    std::size_t passed_count() const;
    std::size_t check_count() const;  // steps that have a check

    // What was wrong with the saved progress when it was loaded, for the student; nullopt if nothing.
    const std::optional<std::string>& progress_notice() const { return progress_notice_; }
    // The last problem saving progress (one line), if the last save failed.
    const std::optional<std::string>& save_problem() const { return save_problem_; }

private:
    void mark_passed();
    void save();

    Lesson lesson_;
    std::optional<std::filesystem::path> progress_file_;
    std::string key_;    // lesson_key(lesson_.source)
    Progress progress_;  // every lesson's, so saving keeps the others
    std::size_t step_ = 0;
    std::optional<CheckResult> task_result_;
    std::optional<std::size_t> chosen_answer_;
    std::optional<std::string> progress_notice_;
    std::optional<std::string> save_problem_;
};

}  // namespace shadelab
