#include "lessons/lesson_pane.h"

#include "ui/markdown_view.h"
#include "ui/panel.h"
#include "ui/theme.h"

#include <imgui.h>

#include <string>

namespace shadelab {

namespace {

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
        const std::string label = (player.passed(i) ? std::string("✓") : std::to_string(i + 1)) + "##step" + std::to_string(i);
        const bool current = i == player.step();
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, palette().current_step);
        if (player.passed(i)) ImGui::PushStyleColor(ImGuiCol_Text, current ? ImVec4(1, 1, 1, 1) : palette().pass);
        if (ImGui::Button(label.c_str(), ImVec2(size * 1.2f, size))) player.go_to(i, state);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", player.lesson().steps[i].title.c_str());
        if (player.passed(i)) ImGui::PopStyleColor();
        if (current) ImGui::PopStyleColor();
        const float next_right = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetStyle().ItemSpacing.x + size * 1.2f;
        if (i + 1 < player.step_count() && next_right < right) ImGui::SameLine();
    }
}

void navigation(LessonPlayer& player, LabState& state) {
    const float third = (ImGui::GetContentRegionAvail().x - 2.0f * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
    ImGui::BeginDisabled(player.step() == 0);
    if (ImGui::Button("◀ Previous", ImVec2(third, 0))) player.previous(state);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Reset this step", ImVec2(third, 0))) player.reset_step(state);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to this step's own state: camera, pick and every setting.");
    ImGui::SameLine();
    ImGui::BeginDisabled(player.step() + 1 == player.step_count());
    if (ImGui::Button("Next ▶", ImVec2(third, 0))) player.next(state);
    ImGui::EndDisabled();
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

void choice_view(LessonPlayer& player, const Choice& choice, const UiFonts& fonts) {
    ImGui::PushFont(fonts.bold);
    ImGui::TextUnformatted("Question");
    ImGui::PopFont();
    ImGui::TextWrapped("%s", choice.question.c_str());
    ImGui::Spacing();
    const auto chosen = player.chosen_answer();
    for (std::size_t i = 0; i < choice.answers.size(); ++i) {
        const Answer& a = choice.answers[i];
        const std::string letter(1, char('A' + i));
        ImGui::PushID(int(i));
        if (ImGui::RadioButton((letter + ". ").c_str(), chosen == i)) player.answer(i);
        ImGui::SameLine(0.0f, 0.0f);
        ImGui::TextWrapped("%s", a.text.c_str());
        ImGui::PopID();
        if (chosen != i) continue;
        ImGui::Indent();
        const std::string verdict = a.correct ? "✓ Right." : "✗ Not quite.";
        colored_wrapped(a.correct ? palette().pass : palette().fail, verdict + (a.explanation.empty() ? "" : " " + a.explanation));
        ImGui::Unindent();
    }
}

}  // namespace

void LessonPane::update(LabState& state, UiState& ui) {
    if (ui.step_request != 0) {
        const long target = long(player_.step()) + ui.step_request;
        player_.go_to(std::size_t(std::max(0L, target)), state);
    }
    ui.highlight = player_.current().highlight;
}

void LessonPane::draw(LabState& state, UiState& ui, const FrameInfo&, const UiFonts& fonts) {
    if (player_.step() != drawn_step_) {
        ImGui::SetScrollY(0.0f);
        drawn_step_ = player_.step();
        show_hint_ = false;
    }
    const CheckResult* result = player_.task_result();

    ImGui::PushFont(fonts.heading);
    ImGui::TextWrapped("%s", player_.lesson().title.c_str());
    ImGui::PopFont();
    ImGui::TextDisabled("Step %zu of %zu  ·  %zu of %zu checks passed", player_.step() + 1, player_.step_count(),
                        player_.passed_count(), player_.check_count());
    step_strip(player_, state);
    navigation(player_, state);
    if (player_.progress_problem()) warning_box(player_.progress_problem()->c_str());
    ImGui::Separator();

    const Step& step = player_.current();
    ImGui::PushFont(fonts.heading);
    ImGui::TextWrapped("%zu. %s", player_.step() + 1, step.title.c_str());
    ImGui::PopFont();
    ImGui::Spacing();
    draw_markdown(step.text, fonts);
    if (step.check) {
        ImGui::Spacing();
        ImGui::Separator();
        ImGui::Spacing();
        if (const auto* task = std::get_if<Task>(&*step.check)) task_view(*task, result, show_hint_, fonts);
        if (const auto* choice = std::get_if<Choice>(&*step.check)) choice_view(player_, *choice, fonts);
    }
    if (teacher_notes_ && !step.teacher_notes.empty()) {
        ImGui::Spacing();
        ImGui::Separator();
        ImGui::PushFont(fonts.bold);
        ImGui::TextUnformatted("Teacher notes");
        ImGui::PopFont();
        note_text(step.teacher_notes.c_str());
    }
    ui.highlight = player_.current().highlight;
}

}  // namespace shadelab
