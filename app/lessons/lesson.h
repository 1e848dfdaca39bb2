// A lesson: plain data read from a TOML file a teacher writes (lesson_parser.h), and apply_step,
// which turns one of its steps into a lab state. Nothing in a lesson is executed: its checks are
// declarative data, evaluated by check.h. The file format: lessons/FORMAT.md.
#pragma once
#include "core/lab_state.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace shadelab {

// One "key=value" of a step's state, as apply_assignment takes it (value in the parameter's text
// form, an OBJ path still relative to the lesson's folder).
struct Assignment {
    std::string key;
    std::string value;
    bool operator==(const Assignment&) const = default;
};

// One condition of a task: either min and/or max (numbers) or equals (the key's text form).
struct Requirement {
    std::string key;  // a state key or a readout key (check_keys.h)
    std::optional<float> min;
    std::optional<float> max;
    std::optional<std::string> equals;  // normalised: "on"/"off" for flags, "blinn-phong", "64"
    bool operator==(const Requirement&) const = default;
};

struct Task {
    std::string task;
    std::string success;  // shown once every requirement holds (may be empty)
    std::string hint;     // may be empty
    std::vector<Requirement> requirements;
    bool operator==(const Task&) const = default;
};

struct Answer {
    std::string text;
    bool correct = false;
    std::string explanation;  // may be empty
    bool operator==(const Answer&) const = default;
};

// A multiple-choice question (type = "choice" in the file).
struct Question {
    std::string question;
    std::vector<Answer> answers;  // at least 2, at least one correct
    bool operator==(const Question&) const = default;
};

using Check = std::variant<Task, Question>;

// Something the step's text says the lab shows ("n·l ≈ 0.30"), as a requirement that must hold in
// the step's own state and pick; `shadelab check-lesson` judges it (claims.h).
struct Claim {
    Requirement requirement;
    std::size_t line = 1, column = 1;  // where its [[step.claim]] table starts in the lesson file
    bool operator==(const Claim&) const = default;
};

// Self-contained: its state is the defaults plus its own assignments, never an earlier step's.
struct Step {
    std::string title;
    std::string text;                         // Markdown
    std::string teacher_notes;                // may be empty
    std::vector<std::string> highlight;       // parameter names
    std::vector<std::string> code_highlight;  // code.highlight: tags of the code pane's lines (core/code_tags.h)
    std::optional<glm::vec3> pick;            // object coordinates
    std::vector<Assignment> state;            // in the order of the file
    std::optional<Check> check;
    std::vector<Claim> claims;  // in the order of the file
    bool operator==(const Step&) const = default;
};

struct Lesson {
    std::string title;
    std::string summary;
    std::vector<Step> steps;       // at least one
    std::filesystem::path source;  // the lesson file; OBJ paths are relative to its folder
    bool operator==(const Lesson&) const = default;
};

// base (normally LabState{}, the lesson's defaults) with steps[step]'s assignments applied in order,
// a relative OBJ mesh path resolved against the lesson's folder, then its pick (pick.active = on).
// Passing LabState{} keeps each step self-contained. Throws std::out_of_range for a step past the
// end and std::invalid_argument for an assignment core rejects (a parsed lesson has none).
LabState apply_step(const LabState& base, const Lesson& lesson, std::size_t step);

}  // namespace shadelab
