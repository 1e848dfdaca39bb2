// The option groups the window and the subcommands share. Each is added to a CLI11 app (each
// group under its heading in the help) and then read: every value checked by our own parsers,
// every problem one line in errors. The lab options: the lesson (--lesson, --step), the state
// (--set, --state), the presentation (--present, the look, --teacher-notes) and --shaders, for the
// window and `render`; the look (--theme, --high-contrast, --ui-scale, --no-antialiasing) and the
// size (--size) for every command that draws.
#pragma once
#include "cli/command_line.h"
#include "cli/output_paths.h"
#include "core/lab_state.h"
#include "lessons/lesson.h"
#include "ui/theme.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

constexpr int kMaxImageSide = 8192;
constexpr float kMinUiScale = 0.5f, kMaxUiScale = 4.0f;

// Parses "WxH" (each side 1..kMaxImageSide).
std::optional<glm::ivec2> parse_size(const std::string& text);

// --size WxH.
class SizeOption {
public:
    // largest: the most each side may be (by default kMaxImageSide on both).
    explicit SizeOption(glm::ivec2 fallback, glm::ivec2 largest = glm::ivec2(kMaxImageSide));
    void add_to(CLI::App& app, const std::string& description, const std::string& group);
    // The size given, else the fallback (also when the one given is bad, which is a line in errors).
    glm::ivec2 read(std::vector<std::string>& errors) const;

private:
    TextOption text_;
    glm::ivec2 fallback_, largest_;
};

// --teacher-notes, in the presentation group: the lab options and `handout` take it.
void add_teacher_notes_flag(CLI::App& app, bool& teacher_notes);

// --set KEY=VALUE, repeatable, in the state group: the lab options and `handout` take it.
class SetOption {
public:
    SetOption();
    void add_to(CLI::App& app);
    // Every assignment given, in order (each one without a value is a line in errors).
    std::vector<std::string> values(std::vector<std::string>& errors) const { return text_.values(errors); }

private:
    TextOption text_;
};

// Applies each assignment to state, in order, then checks the whole state: each problem is one
// line in errors, the assignments' prefixed with "--set ".
void apply_assignments(LabState& state, const std::vector<std::string>& assignments, std::vector<std::string>& errors);

// The look: --theme dark|light|high-contrast (--high-contrast is --theme high-contrast),
// --ui-scale F and --no-antialiasing.
class LookOptions {
public:
    LookOptions();
    void add_to(CLI::App& app);
    // Over base (the presenter's look with --present): what was given wins.
    Look read(Look base, std::vector<std::string>& errors) const;
    bool theme_given() const { return theme_.given() || high_contrast_; }

private:
    TextOption theme_, ui_scale_;
    bool high_contrast_ = false, no_antialiasing_ = false;
};

// What the window and `render` open: a state, perhaps a lesson at a step, and how the lab looks.
struct LabSetup {
    LabState state;
    std::optional<Lesson> lesson;          // --lesson FILE: its step's state, and its pane
    std::optional<std::size_t> step;       // --step N, from 0; nullopt when not given
    std::vector<std::string> assignments;  // the --set values, re-applied over a lesson's step when it opens
    Look look;                             // --theme, --ui-scale, --no-antialiasing, --present
    bool present = false;                  // --present: the presenter look, fullscreen in the window
    bool teacher_notes = false;            // --teacher-notes: the lesson pane shows each step's notes
    std::filesystem::path shaders;         // --shaders DIR; empty: find_shader_directory()
    std::vector<NamedPath> inputs;         // the files read: --lesson, each --state, an OBJ mesh
};

class LabOptions {
public:
    LabOptions();
    void add_to(CLI::App& app);
    // The state starts from base (or a lesson's step, with --lesson), then each --state file, then
    // each --set, so the command line has the last word.
    LabSetup read(const LabState& base, std::vector<std::string>& errors) const;

private:
    void read_state(LabSetup& setup, int step, std::vector<std::string>& errors) const;

    TextOption lesson_, step_, state_, shaders_;
    SetOption set_;
    LookOptions look_;
    bool present_ = false, teacher_notes_ = false;
};

}  // namespace shadelab
