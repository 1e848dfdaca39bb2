// A test script as data (the format: tests/scripts/README.md): what script_parser.h reads from a
// .script file and script_runner.h runs. Each action keeps its line, so every message at run time
// can say "FILE:LINE: ...".
#pragma once
#include "lessons/lesson.h"
#include "ui/ui_state.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace shadelab {

enum class MouseButton { Left, Right };

struct OpenLesson {
    std::filesystem::path file;
    std::size_t step = 0;  // from 0
    Lesson lesson;         // loaded and checked before the script runs
};
struct SetValues {
    std::vector<std::string> assignments;  // "key=value", an OBJ path already joined to the script's folder
};
struct LoadState {
    std::filesystem::path file;
    std::string text;  // read and checked before the script runs
};
struct ShowPanel {
    bool show = true;
};
struct Click {
    glm::vec2 at{0.0f};
    MouseButton button = MouseButton::Left;
};
struct DragMouse {
    glm::vec2 from{0.0f};
    glm::vec2 to{0.0f};
    MouseButton button = MouseButton::Left;
    bool shift = false;
    int steps = 8;
};
struct Scroll {
    float wheel = 0.0f;
    std::optional<glm::vec2> at;  // nullopt: the middle of the 3D view
};
struct PressKeys {
    std::vector<KeyPress> keys;
};
struct StepTo {
    enum Kind { Next, Previous, Reset, Number } kind = Next;
    std::size_t step = 0;  // Number: from 0
};
struct ChooseAnswer {
    std::size_t answer = 0;  // from 0
};
struct RunFrames {
    int count = 1;
};
struct Capture {
    std::filesystem::path file;  // relative to the output folder
};

// An expectation on the value of a state or readout key.
struct ExpectValue {
    Requirement requirement;
    bool differs = false;  // KEY != VALUE: requirement.equals must not hold
};
struct ExpectPicked {
    bool picked = true;
};
struct ExpectStep {
    std::size_t step = 0;  // from 0
};
struct ExpectCheck {
    bool passed = true;
};
struct ExpectAnswer {
    bool right = true;
};

// What one line of a script does, with everything it needs.
using ScriptAction =
    std::variant<OpenLesson, SetValues, LoadState, ShowPanel, Click, DragMouse, Scroll, PressKeys, StepTo, ChooseAnswer,
                 RunFrames, Capture, ExpectValue, ExpectPicked, ExpectStep, ExpectCheck, ExpectAnswer>;

struct ScriptLine {
    int line = 0;
    std::string text;  // the line as written (without its comment), for messages
    ScriptAction action;
};

struct Script {
    std::filesystem::path file;
    glm::ivec2 size{1280, 800};
    std::vector<ScriptLine> lines;  // the lines with an action, in order
};

}  // namespace shadelab
