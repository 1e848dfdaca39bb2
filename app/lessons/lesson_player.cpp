#include "lessons/lesson_player.h"

#include <algorithm>
#include <stdexcept>

namespace shadelab {

LessonPlayer::LessonPlayer(Lesson lesson, std::optional<std::filesystem::path> progress_file)
    : lesson_(std::move(lesson)), progress_file_(std::move(progress_file)), key_(lesson_key(lesson_.source)) {
    if (!progress_file_) return;
    ProgressLoadResult loaded = load_progress(*progress_file_);
    progress_ = std::move(loaded.progress);
    progress_notice_ = std::move(loaded.notice);
    if (!loaded.may_save) progress_file_.reset();
    else if (!loaded.problems.empty()) save();  // the file now holds what was kept, its copy the rest
}

std::size_t LessonPlayer::resume_step() const {
    const auto found = progress_.lessons.find(key_);
    if (found == progress_.lessons.end()) return 0;
    return std::min(found->second.step_reached, step_count() - 1);
}

void LessonPlayer::go_to(std::size_t step, LabState& state) {
    step_ = std::min(step, step_count() - 1);
    state = apply_step(LabState{}, lesson_, step_);
    task_result_.reset();
    chosen_answer_.reset();
    const bool known = progress_.lessons.count(key_) > 0;
    LessonProgress& mine = progress_.lessons[key_];
    if (!known || mine.step_reached != step_) {
        mine.step_reached = step_;
        save();
    }
}

const CheckResult* LessonPlayer::update_task(const LabState& state, const PickReadouts& readouts) {
    const auto* task = current().check ? std::get_if<Task>(&*current().check) : nullptr;
    if (!task) {
        task_result_.reset();
        return nullptr;
    }
    task_result_ = evaluate_task(*task, state, readouts);
    if (task_result_->passed) mark_passed();
    return &*task_result_;
}

QuestionResult LessonPlayer::answer(std::size_t index) {
    const auto* question = current().check ? std::get_if<Question>(&*current().check) : nullptr;
    if (!question) throw std::logic_error("step " + std::to_string(step_ + 1) + " has no question to answer");
    QuestionResult result = evaluate_question(*question, index);  // throws for a bad index
    chosen_answer_ = index;
    if (result.correct) mark_passed();
    return result;
}

bool LessonPlayer::passed(std::size_t step) const {
    const auto found = progress_.lessons.find(key_);
    return found != progress_.lessons.end() && found->second.passed_checks.count(step) > 0;
}

std::size_t LessonPlayer::passed_count() const {
    std::size_t count = 0;
    for (std::size_t i = 0; i < step_count(); ++i) count += passed(i) ? 1 : 0;
    return count;
}

std::size_t LessonPlayer::check_count() const {
    return std::size_t(
        std::count_if(lesson_.steps.begin(), lesson_.steps.end(), [](const Step& s) { return s.check.has_value(); }));
}

void LessonPlayer::mark_passed() {
    if (passed(step_)) return;
    progress_.lessons[key_].passed_checks.insert(step_);
    save();
}

void LessonPlayer::save() {
    if (!progress_file_) return;
    save_problem_ = save_progress(progress_, *progress_file_);
    if (save_problem_) save_problem_ = "Progress not saved: " + *save_problem_;
}

}  // namespace shadelab
