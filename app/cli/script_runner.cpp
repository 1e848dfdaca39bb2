#include "cli/script_runner.h"

#include "cli/exit_codes.h"
#include "cli/script_expect.h"
#include "cli/script_input.h"
#include "core/overloaded.h"
#include "core/message_text.h"
#include "core/output_files.h"
#include "core/params.h"

namespace shadelab {

namespace fs = std::filesystem;

namespace {

class Runner {
public:
    Runner(const Script& script, HeadlessLab& lab, const fs::path& out_dir, std::ostream& err)
        : script_(script), lab_(lab), out_dir_(out_dir), err_(err) {}

    ScriptOutcome run();

private:
    void perform(const ScriptAction& action);
    void expect(const ScriptLine& line);
    void apply(const std::vector<std::string>& errors);
    void go_to(const StepTo& to);
    void answer(const ChooseAnswer& choose);
    void capture(const Capture& capture);
    LessonPlayer& require_lesson(const char* what);
    void frame() { lab_.frame(state_); }

    const Script& script_;
    HeadlessLab& lab_;
    const fs::path& out_dir_;
    std::ostream& err_;
    LabState state_;
    ScriptOutcome outcome_;
    OutputFiles outputs_;  // the captures of this run, taken back if it stops
};

ScriptOutcome Runner::run() {
    frame();  // the first frame lays out the view, so the first click knows where it lands
    for (const ScriptLine& line : script_.lines) {
        try {
            if (is_expectation(line.action)) expect(line);
            else perform(line.action);
        } catch (const ScriptError& e) {
            // Found only now, so the script was bad input all along: it leaves nothing behind.
            outputs_.remove_all();
            outcome_.captures = 0;
            err_ << escape_controls(script_.file.string()) << ":" << line.line << ": " << escape_controls(e.what())
                 << "\n";
            outcome_.exit_code = kExitBadInput;
            return outcome_;
        }
    }
    outcome_.exit_code = outcome_.failed > 0 ? kExitFailure : kExitOk;
    return outcome_;
}

void Runner::expect(const ScriptLine& line) {
    ++outcome_.expectations;
    const PickReadouts readouts = lab_.view().info().readouts();
    const ExpectContext context{state_, readouts, lab_.lesson()};
    if (const auto differed = check_expectation(line.action, context)) {
        ++outcome_.failed;
        err_ << escape_controls(script_.file.string()) << ":" << line.line << ": " << escape_controls(line.text) << ": "
             << escape_controls(*differed) << "\n";
    }
}

// Assignments were checked when the script was read; only the relations between parameters
// (camera.near < camera.far, ...) can still be wrong.
void Runner::apply(const std::vector<std::string>& errors) {
    if (!errors.empty()) throw ScriptError(errors.front());
    if (const auto invalid = validate(state_); !invalid.empty()) throw ScriptError(invalid.front());
    frame();
}

void Runner::perform(const ScriptAction& action) {
    const Overloaded perform_action{
        [&](const OpenLesson& a) {
            lab_.open_lesson(a.lesson, LessonOptions{std::nullopt, a.step, false}, state_);
            frame();
        },
        [&](const SetValues& a) {
            std::vector<std::string> errors;
            for (const auto& assignment : a.assignments)
                if (auto e = apply_assignment(state_, assignment)) errors.push_back(*e);
            apply(errors);
        },
        [&](const LoadState& a) { apply(apply_state_text(state_, a.text, a.file.string())); },
        [&](const ShowPanel& a) {
            lab_.view().ui.show_panel = a.show;
            frame();
        },
        [&](const Click& a) { click(lab_, state_, a); },
        [&](const DragMouse& a) { drag(lab_, state_, a); },
        [&](const Scroll& a) { scroll(lab_, state_, a); },
        [&](const PressKeys& a) { press_keys(lab_, state_, a); },
        [&](const StepTo& a) { go_to(a); },
        [&](const ChooseAnswer& a) { answer(a); },
        [&](const RunFrames& a) {
            for (int i = 0; i < a.count; ++i) frame();
        },
        [&](const Capture& a) { capture(a); },
        [&](const auto&) {},  // expectations: expect()
    };
    std::visit(perform_action, action);
}

LessonPlayer& Runner::require_lesson(const char* what) {
    if (!lab_.lesson()) throw ScriptError(std::string(what) + " needs a lesson open first (lesson FILE)");
    return *lab_.lesson();
}

void Runner::go_to(const StepTo& to) {
    LessonPlayer& p = require_lesson("step");
    switch (to.kind) {
        case StepTo::Next: p.next(state_); break;
        case StepTo::Previous: p.previous(state_); break;
        case StepTo::Reset: p.reset_step(state_); break;
        case StepTo::Number:
            if (to.step >= p.step_count())
                throw ScriptError("step " + std::to_string(to.step + 1) +
                                  " is not accepted: the lesson has steps 1 to " + std::to_string(p.step_count()));
            p.go_to(to.step, state_);
            break;
    }
    frame();
}

void Runner::answer(const ChooseAnswer& choose) {
    LessonPlayer& p = require_lesson("answer");
    const std::string step = "step " + std::to_string(p.step() + 1);
    const Question* question = p.current().check ? std::get_if<Question>(&*p.current().check) : nullptr;
    if (!question) throw ScriptError("answer: " + step + " has no question");
    if (choose.answer >= question->answers.size())
        throw ScriptError("answer " + std::to_string(choose.answer + 1) + " is not accepted: the question of " + step +
                          " has answers 1 to " + std::to_string(question->answers.size()));
    p.answer(choose.answer);
    frame();
}

void Runner::capture(const Capture& c) {
    const fs::path file = out_dir_ / c.file;
    std::optional<std::string> failed = outputs_.create_folder(file.parent_path());
    if (!failed) failed = outputs_.write_png(file, lab_.settled_frame(state_));
    if (failed) throw ScriptError("capture: " + *failed);
    ++outcome_.captures;
}

}  // namespace

ScriptOutcome run_script(const Script& script, HeadlessLab& lab, const fs::path& out_dir, std::ostream& err) {
    return Runner(script, lab, out_dir, err).run();
}

}  // namespace shadelab
