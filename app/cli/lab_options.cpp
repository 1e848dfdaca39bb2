#include "cli/lab_options.h"

#include "core/mesh.h"
#include "core/params.h"
#include "core/read_file.h"
#include "lessons/lesson_parser.h"

#include <CLI/CLI.hpp>
#include <algorithm>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

const std::string kLessonGroup = "Lesson", kStateGroup = "State", kPresentationGroup = "Presentation";

// A lesson with step (from 1) checked against its steps; nullopt after saying what is wrong.
std::optional<Lesson> load_lesson_at(const fs::path& path, int step, const std::string& option,
                                     std::vector<std::string>& errors) {
    LessonLoadResult lesson = load_lesson(path);
    for (const auto& e : lesson.errors) errors.push_back(option + " " + e);
    if (!lesson.lesson) return std::nullopt;
    const int steps = int(lesson.lesson->steps.size());
    if (step < 1 || step > steps) {
        errors.push_back("--step " + std::to_string(step) + " is not accepted: " + path.string() + " has steps 1 to " +
                         std::to_string(steps));
        return std::nullopt;
    }
    return std::move(lesson.lesson);
}

// A lesson (.toml) gives the state of one of its steps; any other file is KEY=VALUE lines.
void apply_state_file(LabState& state, const fs::path& path, int step, std::vector<std::string>& errors) {
    if (path.extension() == ".toml") {
        if (const auto lesson = load_lesson_at(path, step, "--state", errors))
            state = apply_step(state, *lesson, std::size_t(step - 1));
        return;
    }
    std::string error;
    const auto text = read_input_file(path, kStateFile, error);
    if (!text) {
        errors.push_back("--state " + error);
        return;
    }
    for (auto& e : apply_state_text(state, *text, path.string())) errors.push_back(std::move(e));
}

}  // namespace

std::optional<glm::ivec2> parse_size(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    const auto w = parse_int(text.substr(0, x)), h = parse_int(text.substr(x + 1));
    if (!w || !h) return std::nullopt;
    const glm::ivec2 size{*w, *h};
    if (size.x < 1 || size.y < 1 || size.x > kMaxImageSide || size.y > kMaxImageSide) return std::nullopt;
    return size;
}

static std::string size_text(glm::ivec2 size) { return std::to_string(size.x) + "x" + std::to_string(size.y); }

static std::string most_text(glm::ivec2 largest) {
    return largest.x == largest.y ? std::to_string(largest.x) + " on a side" : size_text(largest);
}

SizeOption::SizeOption(glm::ivec2 fallback, glm::ivec2 largest)
    : text_("--size", "WxH",
            (largest.x == largest.y ? "WxH, each side from 1 to " + std::to_string(largest.x)
                                    : "WxH, from 1x1 to " + size_text(largest)) +
                " (for example " + size_text(fallback) + ")"),
      fallback_(fallback),
      largest_(largest) {}

void SizeOption::add_to(CLI::App& app, const std::string& description, const std::string& group) {
    text_.add_to(app, description + ", default " + size_text(fallback_) + ", at most " + most_text(largest_), group);
}

glm::ivec2 SizeOption::read(std::vector<std::string>& errors) const {
    const auto text = text_.value(errors);
    if (!text) return fallback_;
    if (const auto size = parse_size(*text); size && size->x <= largest_.x && size->y <= largest_.y) return *size;
    errors.push_back(text_.not_accepted(*text));
    return fallback_;
}

void add_teacher_notes_flag(CLI::App& app, bool& teacher_notes) {
    app.add_flag("--teacher-notes", teacher_notes, "show each lesson step's notes for the teacher")
        ->group(kPresentationGroup);
}

SetOption::SetOption() : text_("--set", "KEY=VALUE", "KEY=VALUE (shadelab params lists the keys)") {}

void SetOption::add_to(CLI::App& app) {
    text_.add_to(app, "set one parameter (repeatable; applied last; shadelab params lists them)", kStateGroup);
}

void apply_assignments(LabState& state, const std::vector<std::string>& assignments, std::vector<std::string>& errors) {
    for (const auto& assignment : assignments)
        if (auto error = apply_assignment(state, assignment)) errors.push_back("--set " + *error);
    for (auto& e : validate(state)) errors.push_back(std::move(e));
}

LookOptions::LookOptions()
    : theme_("--theme", "NAME", "one of " + comma_list(theme_names())),
      ui_scale_("--ui-scale", "F", "a number from " + format_float(kMinUiScale) + " to " + format_float(kMaxUiScale)) {}

void LookOptions::add_to(CLI::App& app) {
    theme_.add_to(app, "dark (default), light (white, for slides and print) or high-contrast", kPresentationGroup);
    ui_scale_.add_to(app,
                     "fonts, panels, labels and lines F times larger (0.5 to 4; default 1 in the window, and in a "
                     "picture as a 1280x720 one is)",
                     kPresentationGroup);
    app.add_flag("--high-contrast", high_contrast_, "the high-contrast theme: white on black, bright frames")
        ->group(kPresentationGroup);
    app.add_flag("--no-antialiasing", no_antialiasing_, "draw the view without multisampling (faster, jagged edges)")
        ->group(kPresentationGroup);
}

Look LookOptions::read(Look look, std::vector<std::string>& errors) const {
    if (high_contrast_) look.theme = Theme::HighContrast;
    if (const auto text = theme_.value(errors)) {
        const auto theme = parse_theme(*text);
        if (!theme) errors.push_back(theme_.not_accepted(*text));
        else if (high_contrast_ && *theme != Theme::HighContrast)
            errors.push_back("--theme " + *text + " and --high-contrast exclude each other");
        else look.theme = *theme;
    }
    if (const auto text = ui_scale_.value(errors)) {
        const auto scale = parse_float(*text);
        if (scale && *scale >= kMinUiScale && *scale <= kMaxUiScale) look.ui_scale = *scale;
        else errors.push_back(ui_scale_.not_accepted(*text));
    }
    if (no_antialiasing_) look.antialiasing = false;
    return look;
}

LabOptions::LabOptions()
    : lesson_("--lesson", "FILE", "a lesson file (.toml)"),
      step_("--step", "N", "a step number (1 is the first)"),
      state_("--state", "FILE", "a file of KEY=VALUE lines, or a lesson (.toml)"),
      shaders_("--shaders", "DIR", "a folder of GLSL files") {}

void LabOptions::add_to(CLI::App& app) {
    lesson_.add_to(app, "a lesson (.toml): the state of its step N, and its pane", kLessonGroup);
    step_.add_to(app, "with a lesson: its step N (default 1; in the window: where you left off)", kLessonGroup);
    state_.add_to(app, "a file of KEY=VALUE lines ('#' starts a comment), or a lesson (.toml) at --step N",
                  kStateGroup);
    set_.add_to(app);
    app.add_flag("--present", present_, "classroom mode: high contrast, UI scale 1.5, fullscreen in the window")
        ->group(kPresentationGroup);
    look_.add_to(app);
    add_teacher_notes_flag(app, teacher_notes_);
    shaders_.add_to(app, "load the GLSL files from DIR (also: SHADELAB_SHADERS)", kPresentationGroup);
}

LabSetup LabOptions::read(const LabState& base, std::vector<std::string>& errors) const {
    LabSetup setup;
    setup.state = base;
    int step = 1;
    if (const auto text = step_.value(errors)) {
        if (const auto n = parse_int(*text)) step = *n;  // a lesson says which steps it has
        else errors.push_back(step_.not_accepted(*text));
        setup.step = step >= 1 ? std::size_t(step - 1) : 0;  // step - 1 alone overflows for INT_MIN
    }
    setup.present = present_;
    setup.teacher_notes = teacher_notes_;
    setup.look = look_.read(present_ ? Look{kPresenterUiScale, Theme::HighContrast} : Look{}, errors);
    if (const auto shaders = shaders_.value(errors)) setup.shaders = *shaders;
    read_state(setup, step, errors);
    return setup;
}

void LabOptions::read_state(LabSetup& setup, int step, std::vector<std::string>& errors) const {
    const auto lesson_file = lesson_.value(errors);
    if (lesson_file) {
        setup.inputs.push_back({"--lesson", *lesson_file});
        setup.lesson = load_lesson_at(*lesson_file, step, "--lesson", errors);
        if (setup.lesson) setup.state = apply_step(LabState{}, *setup.lesson, std::size_t(step - 1));  // the step alone
    }
    const std::vector<std::string> state_files = state_.values(errors);
    for (const auto& file : state_files) {
        setup.inputs.push_back({"--state", file});
        apply_state_file(setup.state, file, step, errors);
    }
    const bool lesson_state = std::any_of(state_files.begin(), state_files.end(),
                                          [](const std::string& f) { return fs::path(f).extension() == ".toml"; });
    if (setup.step && !lesson_file && !lesson_state)
        errors.push_back("--step needs a lesson: --lesson FILE.toml or --state FILE.toml");
    setup.assignments = set_.values(errors);
    apply_assignments(setup.state, setup.assignments, errors);
    if (!is_builtin_mesh(setup.state.mesh)) setup.inputs.push_back({"the mesh", setup.state.mesh});
}

}  // namespace shadelab
