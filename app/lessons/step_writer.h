// Lessons written from the lab: the TOML of a step that shows the lab as it is ("Copy this view as
// a lesson step" in the window), and the text of a new lesson (`shadelab new-lesson`). What they
// write is what lessons/FORMAT.md describes, so check-lesson accepts it, and loading the step gives
// back the state it was written from (apply_step(LabState{}, lesson, step) == state).
#pragma once
#include "core/lab_state.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

// One [[step]] table: the title, a text to replace, the highlighted controls, the code pane's
// highlighted lines (code.highlight, tags of core/code_tags.h), the pick, and in [step.state]
// every parameter whose value differs from the defaults (the camera and the overlays among them).
// lesson_file, when given, is where the step goes: an OBJ mesh inside its folder is then written
// relative to it, as a lesson must name it.
std::string lesson_step_toml(const LabState& state, const std::vector<std::string>& highlight,
                             const std::vector<std::string>& code_highlight = {},
                             const std::optional<std::filesystem::path>& lesson_file = std::nullopt);

// A whole lesson: its title and summary, and one step showing the lab's defaults.
std::string new_lesson_toml(const std::string& title);

// A TOML basic string: "text" with \", \\ and control characters escaped.
std::string toml_string(const std::string& text);

}  // namespace shadelab
