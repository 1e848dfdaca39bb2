// The teacher's own screen while the projector shows the class view: the current step's number
// and title, its teacher notes (Markdown, as the lesson pane lays text out), the next step's
// title, the time of day and the time since the notes opened. It only reads the lesson player:
// the class view's window moves the steps, and keys pressed here are passed on to it.
#pragma once
#include "lessons/lesson_player.h"
#include "ui/imgui_session.h"

#include <string>

namespace shadelab {

// "ShadeLab notes: step 2 of 6, Title" (the window's title, so the step shows in a task bar).
std::string presenter_notes_title(const LessonPlayer* player);

// "12:34", or "1:02:03" from an hour on: seconds since the notes opened.
std::string elapsed_text(double seconds);

// Fills the current ImGui frame's whole display. player: nullptr without a lesson. clock: the time
// of day as "14:05".
void draw_presenter_notes(const LessonPlayer* player, const std::string& clock, double elapsed_seconds,
                          const UiFonts& fonts);

}  // namespace shadelab
