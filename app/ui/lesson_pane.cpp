#include "ui/lesson_pane.h"

#include "lessons/lesson_parser.h"
#include "ui/fitted_widgets.h"
#include "ui/markdown_view.h"
#include "ui/panel.h"
#include "ui/text_style.h"
#include "ui/theme.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace shadelab {

namespace {

std::optional<std::filesystem::file_time_type> modified(const std::filesystem::path& file) {
    std::error_code error;
    const auto time = std::filesystem::last_write_time(file, error);
    if (error) return std::nullopt;
    return time;
}

void colored_wrapped(const ImVec4& color, const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

// One small button per step: its number, or a tick once its check is passed. The current step is
// filled; clicking any goes there.
void step_strip(LessonPlayer& player, LabState& state) {
    const float size = ImGui::GetFrameHeight();
    const float right = ImGui::GetContentRegionAvail().x + ImGui::GetCursorPosX();
    for (std::size_t i = 0; i < player.step_count(); ++i) {
        const std::string label = (player.passed(i) ? std::string("✓") : std::to_string(i + 1)) + "##step" +
                                  std::to_string(i);
        const bool current = i == player.step();
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, palette().current_step);
        if (player.passed(i)) ImGui::PushStyleColor(ImGuiCol_Text, current ? ImVec4(1, 1, 1, 1) : palette().pass);
        if (ImGui::Button(label.c_str(), ImVec2(size * 1.2f, size))) player.go_to(i, state);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", player.lesson().steps[i].title.c_str());
        if (player.passed(i)) ImGui::PopStyleColor();
        if (current) ImGui::PopStyleColor();
        const float next_right = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetStyle().ItemSpacing.x +
                                 size * 1.2f;
        if (i + 1 < player.step_count() && next_right < right) ImGui::SameLine();
    }
}

// Returns true when the student asks for the next lesson (Next on the last step). The three
// buttons share a line when their labels fit in it, else each takes a line of its own.
bool navigation(LessonPlayer& player, LabState& state, bool has_next_lesson) {
    const bool last = player.step() + 1 == player.step_count();
    const char* labels[3] = {"◀ Previous", "Reset this step", last && has_next_lesson ? "Next lesson ▶" : "Next ▶"};
    const float spacing = ImGui::GetStyle().ItemSpacing.x, available = ImGui::GetContentRegionAvail().x;
    const float third = (available - 2.0f * spacing) / 3.0f;
    const bool one_line = std::all_of(labels, labels + 3, [&](const char* l) { return button_width(l) <= third; });
    const ImVec2 size(one_line ? third : available, 0);
    const auto next_to = [&] {
        if (one_line) ImGui::SameLine();
    };
    ImGui::BeginDisabled(player.step() == 0);
    if (ImGui::Button(labels[0], size)) player.previous(state);
    ImGui::EndDisabled();
    next_to();
    if (ImGui::Button(labels[1], size)) player.reset_step(state);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to this step's own state: camera, pick and every setting.");
    next_to();
    ImGui::BeginDisabled(last && !has_next_lesson);
    const bool pressed = ImGui::Button(labels[2], size);
    ImGui::EndDisabled();
    if (pressed && !last) player.next(state);
    return pressed && last;
}

void task_view(const Task& task, const CheckResult* result, bool& show_hint, const UiFonts& fonts) {
    ImGui::PushFont(fonts.bold);
    ImGui::TextUnformatted("Your task");
    ImGui::PopFont();
    ImGui::TextWrapped("%s", task.task.c_str());
    if (!result) return;
    ImGui::Spacing();
    if (result->passed) {
        colored_wrapped(palette().pass, "✓ Done. " + task.success);
        return;
    }
    for (const RequirementResult& r : result->requirements)
        colored_wrapped(r.holds ? palette().pass : palette().fail, (r.holds ? "✓ " : "✗ ") + r.message());
    if (task.hint.empty()) return;
    if (!show_hint) {
        show_hint = ImGui::SmallButton("Show a hint");
    } else {
        note_text(("Hint: " + task.hint).c_str());
    }
}

void question_view(LessonPlayer& player, const Question& question, const UiFonts& fonts) {
    ImGui::PushFont(fonts.bold);
    ImGui::TextUnformatted("Question");
    ImGui::PopFont();
    ImGui::TextWrapped("%s", question.question.c_str());
    ImGui::Spacing();
    const auto chosen = player.chosen_answer();
    for (std::size_t i = 0; i < question.answers.size(); ++i) {
        const Answer& a = question.answers[i];
        const std::string letter(1, char('A' + i));
        ImGui::PushID(int(i));
        if (ImGui::RadioButton((letter + ". ").c_str(), chosen == i)) player.answer(i);
        ImGui::SameLine(0.0f, 0.0f);
        ImGui::TextWrapped("%s", a.text.c_str());
        ImGui::PopID();
        if (chosen != i) continue;
        ImGui::Indent();
        const std::string verdict = a.correct ? "✓ Right." : "✗ Not quite.";
        colored_wrapped(a.correct ? palette().pass : palette().fail,
                        verdict + (a.explanation.empty() ? "" : " " + a.explanation));
        ImGui::Unindent();
    }
}

}  // namespace

LessonPane::LessonPane(Lesson lesson, const LessonOptions& options, LabState& state)
    : options_(options), shelf_(lessons_beside(lesson.source)) {
    player_ = std::make_unique<LessonPlayer>(std::move(lesson), options_.progress_file);
    player_->go_to(options_.step.value_or(player_->resume_step()), state);
    source_time_ = modified(player_->lesson().source);
}

const ShelfEntry* LessonPane::next_lesson() const {
    const std::size_t at = shelf_index(shelf_, player_->lesson().source);
    return at + 1 < shelf_.size() ? &shelf_[at + 1] : nullptr;
}

void LessonPane::open(const std::filesystem::path& file, LabState& state) {
    LessonLoadResult loaded = load_lesson(file);
    if (!loaded.lesson) {
        open_error_ = loaded.errors.front();
        return;
    }
    open_error_.clear();
    reload_error_.clear();
    player_ = std::make_unique<LessonPlayer>(std::move(*loaded.lesson), options_.progress_file);
    player_->go_to(player_->resume_step(), state);
    source_time_ = modified(player_->lesson().source);
}

bool LessonPane::source_changed() const { return modified(player_->lesson().source) != source_time_; }

// The step shown stays (or, after "Append this view", the new last step), with its new state.
void LessonPane::reload_if_changed(LabState& state, UiState& ui) {
    if (!source_changed()) return;
    const std::filesystem::path file = player_->lesson().source;
    source_time_ = modified(file);
    LessonLoadResult loaded = load_lesson(file);
    if (!loaded.lesson) {
        reload_error_ = "Not reloaded (the last good version is shown): " + loaded.errors.front();
        return;
    }
    reload_error_.clear();
    const std::size_t step = ui.files.show_last_step ? loaded.lesson->steps.size() - 1 : player_->step();
    ui.files.show_last_step = false;
    player_ = std::make_unique<LessonPlayer>(std::move(*loaded.lesson), options_.progress_file);
    player_->go_to(step, state);
}

void LessonPane::lesson_chooser(LabState& state) {
    const std::size_t at = shelf_index(shelf_, player_->lesson().source);
    ImGui::SetNextItemWidth(-1.0f);
    const std::string count = "Lesson " + std::to_string(at + 1) + " of " + std::to_string(shelf_.size());
    const std::string longer = count + "  ·  choose another";
    const float room = ImGui::GetContentRegionAvail().x - ImGui::GetFrameHeight() -
                       2.0f * ImGui::GetStyle().FramePadding.x;
    const std::string preview = at >= shelf_.size()                             ? "Choose a lesson"
                                : ImGui::CalcTextSize(longer.c_str()).x <= room ? longer
                                                                                : count;
    if (ImGui::BeginCombo("##lessons", preview.c_str())) {
        for (std::size_t i = 0; i < shelf_.size(); ++i)
            if (ImGui::Selectable((std::to_string(i + 1) + ". " + shelf_[i].title).c_str(), i == at) && i != at)
                open(shelf_[i].file, state);
        ImGui::EndCombo();
    }
    if (!open_error_.empty()) warning_box(open_error_.c_str());
}

void LessonPane::update(LabState& state, UiState& ui) {
    reload_if_changed(state, ui);
    if (ui.step_request != 0) {
        const long target = long(player_->step()) + ui.step_request;
        const ShelfEntry* next = next_lesson();
        if (target >= long(player_->step_count()) && next) open(next->file, state);
        else player_->go_to(std::size_t(std::max(0L, target)), state);
    }
    show_step(ui);
}

void LessonPane::show_step(UiState& ui) const {
    ui.files.lesson = player_->lesson().source;
    ui.highlight = player_->current().highlight;
    ui.code.highlight = player_->current().code_highlight;
    ui.task_keys.clear();
    if (const Task* task = player_->current().check ? std::get_if<Task>(&*player_->current().check) : nullptr)
        for (const Requirement& r : task->requirements) ui.task_keys.push_back(r.key);
}

void LessonPane::draw(LabState& state, UiState& ui, const FrameInfo&, const UiFonts& fonts) {
    if (player_->step() != drawn_step_) {
        ImGui::SetScrollY(0.0f);
        drawn_step_ = player_->step();
        show_hint_ = false;
    }
    const CheckResult* result = player_->task_result();

    if (shelf_.size() > 1) lesson_chooser(state);
    if (!reload_error_.empty()) warning_box(reload_error_.c_str());
    ImGui::PushFont(fonts.heading);
    ImGui::TextWrapped("%s", player_->lesson().title.c_str());
    ImGui::PopFont();
    ImGui::TextDisabled("Step %zu of %zu  ·  %zu of %zu checks passed", player_->step() + 1, player_->step_count(),
                        player_->passed_count(), player_->check_count());
    step_strip(*player_, state);
    const ShelfEntry* next = next_lesson();
    if (navigation(*player_, state, next != nullptr) && next) {
        open(next->file, state);
        return;  // the next frame draws the new lesson
    }
    if (player_->progress_notice()) warning_box(player_->progress_notice()->c_str());
    if (player_->save_problem()) warning_box(player_->save_problem()->c_str());
    ImGui::Separator();

    const Step& step = player_->current();
    ImGui::PushFont(fonts.heading);
    ImGui::TextWrapped("%zu. %s", player_->step() + 1, step.title.c_str());
    ImGui::PopFont();
    ImGui::Spacing();
    draw_markdown(step.text, fonts);
    if (step.check) {
        ImGui::Spacing();
        ImGui::Separator();
        ImGui::Spacing();
        if (const auto* task = std::get_if<Task>(&*step.check)) task_view(*task, result, show_hint_, fonts);
        if (const auto* question = std::get_if<Question>(&*step.check)) question_view(*player_, *question, fonts);
    }
    if (options_.teacher_notes && !step.teacher_notes.empty()) {
        ImGui::Spacing();
        ImGui::Separator();
        ImGui::PushFont(fonts.bold);
        ImGui::TextUnformatted("Teacher notes");
        ImGui::PopFont();
        note_text(step.teacher_notes.c_str());
    }
    show_step(ui);
}

}  // namespace shadelab
