#include "ui/presenter_notes.h"

#include "ui/markdown_view.h"
#include "ui/text_style.h"

#include <cstdio>
#include <imgui.h>

namespace shadelab {

namespace {

// "2 of 6"
std::string step_of(const LessonPlayer& player) {
    return std::to_string(player.step() + 1) + " of " + std::to_string(player.step_count());
}

// The step line and, at its right edge, the clock.
void top_line(const LessonPlayer& player, const std::string& clock, double elapsed_seconds, const UiFonts& fonts) {
    ImGui::PushFont(fonts.mono);
    ImGui::TextUnformatted(("Step " + step_of(player) + "  ·  " + player.lesson().title).c_str());
    const std::string time = clock + "   elapsed " + elapsed_text(elapsed_seconds);
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(time.c_str()).x);
    ImGui::TextUnformatted(time.c_str());
    ImGui::PopFont();
}

void next_line(const LessonPlayer& player, const UiFonts& fonts) {
    ImGui::PushFont(fonts.bold);
    if (player.step() + 1 < player.step_count()) {
        const std::size_t next = player.step() + 1;
        ImGui::TextWrapped("Next: %zu. %s", next + 1, player.lesson().steps[next].title.c_str());
    } else {
        ImGui::TextUnformatted("Next: the end of the lesson");
    }
    ImGui::PopFont();
}

}  // namespace

std::string presenter_notes_title(const LessonPlayer* player) {
    if (!player) return "ShadeLab notes: no lesson";
    return "ShadeLab notes: step " + step_of(*player) + ", " + player->current().title;
}

std::string elapsed_text(double seconds) {
    const long total = seconds > 0.0 ? long(seconds) : 0;
    char text[32];
    if (total >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
    else std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
    return text;
}

void draw_presenter_notes(const LessonPlayer* player, const std::string& clock, double elapsed_seconds,
                          const UiFonts& fonts) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(io.DisplaySize);
    ImGui::Begin("Teacher notes", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings);
    if (!player) {
        note_text("No lesson is open: the notes follow a lesson (shadelab --lesson FILE --presenter-notes).");
        ImGui::End();
        return;
    }
    top_line(*player, clock, elapsed_seconds, fonts);
    ImGui::Separator();
    ImGui::PushFont(fonts.heading);
    ImGui::TextWrapped("%zu. %s", player->step() + 1, player->current().title.c_str());
    ImGui::PopFont();
    ImGui::Spacing();
    // The notes scroll between the title and the next step's line, which stays in sight.
    const float footer = ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
    ImGui::BeginChild("notes", ImVec2(0.0f, -footer));
    const std::string& notes = player->current().teacher_notes;
    if (notes.empty()) note_text("No teacher notes for this step.");
    else draw_markdown(notes, fonts);
    ImGui::EndChild();
    ImGui::Separator();
    next_line(*player, fonts);
    ImGui::End();
}

}  // namespace shadelab
