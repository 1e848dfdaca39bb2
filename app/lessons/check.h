// Evaluating a step's check: a task against the current state and readout (every requirement
// with its current value, so the player can say why it does not pass yet), or a chosen answer.
#pragma once
#include "lessons/check_keys.h"
#include "lessons/lesson.h"

#include <cstddef>
#include <string>
#include <vector>

namespace shadelab {

struct RequirementResult {
    std::string key;
    bool holds = false;
    std::string value;            // the current value as text, or "undefined (nothing picked)" (or another reason)
    std::string needs;            // "100..160", "at least 100", "at most 160", or the value equals asks for
    std::string message() const;  // "blinn_exponent is 40, needs 100..160"
};

struct CheckResult {
    bool passed = false;                          // every requirement holds
    std::vector<RequirementResult> requirements;  // in the order of the task
};

// Throws std::invalid_argument for a requirement whose key check_keys.h does not know (a parsed
// lesson has none).
CheckResult evaluate_task(const Task& task, const LabState& state, const PickReadouts& readouts);

struct QuestionResult {
    bool correct = false;
    std::string explanation;
};

// Throws std::out_of_range for an answer index past the end.
QuestionResult evaluate_question(const Question& question, std::size_t answer);

}  // namespace shadelab
