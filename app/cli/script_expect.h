// A script's `expect` lines (tests/scripts/README.md): reading one (after the word "expect") and
// whether it holds now.
// Values are judged by evaluate_task with a one-requirement task, so a script says what differed
// in the same words the lesson pane uses ("blinn_exponent is 40, needs 100..160").
#pragma once
#include "cli/script_actions.h"
#include "lessons/check_keys.h"
#include "lessons/lesson_player.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

// A script that cannot go on (the message without "FILE:LINE: "): `step` with no lesson open,
// `answer` on a step without a question, `expect check` on a step without a task.
struct ScriptError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// words: the line's words after "expect". nullopt and error (what is wrong, what is accepted).
std::optional<ScriptAction> parse_expectation(const std::vector<std::string>& words, std::string& error);

// What the script's expectations look at, as of the last frame.
struct ExpectContext {
    const LabState& state;
    const PickReadouts& readouts;  // at the pick, and the other half's in the compare view
    const LessonPlayer* lesson;    // nullptr: none open
};

// nullopt when the expectation holds, else what differed ("shading is gouraud, needs phong").
// Throws ScriptError when it cannot be asked (a lesson expectation with no lesson open, ...).
// Precondition: action holds one of the Expect* kinds.
std::optional<std::string> check_expectation(const ScriptAction& action, const ExpectContext& context);

bool is_expectation(const ScriptAction& action);

}  // namespace shadelab
