#include "cli/script_command.h"

#include "cli/exit_codes.h"
#include "cli/lab_options.h"
#include "cli/output_paths.h"
#include "cli/script_parser.h"
#include "cli/script_runner.h"
#include "render/shader_program.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

struct ScriptOptions {
    fs::path script;
    fs::path out_dir = ".";
    Look look;
};

// What CLI11 fills for `script`, and how it becomes ScriptOptions.
class ScriptArguments {
public:
    void add_to(CLI::App& app) {
        app.add_option("FILE", script_, "the script (see tests/scripts/README.md)")->type_name("FILE.script");
        out_dir_.add_to(app, "the folder for the captures, default the current one", "Options");
        look_.add_to(app);
    }
    ScriptOptions read(const CLI::App& app, std::vector<std::string>& errors) const {
        report_left_over(app, "script takes one script file (see shadelab script --help)", errors);
        ScriptOptions o{script_, ".", look_.read({}, errors)};
        if (const auto out_dir = out_dir_.value(errors)) o.out_dir = *out_dir;
        if (o.script.empty()) errors.push_back("script needs a script file (see tests/scripts/README.md)");
        return o;
    }

private:
    std::string script_;
    TextOption out_dir_{"--out-dir", "DIR", "a folder for the captures (DIR)"};
    LookOptions look_;
};

std::string summary(const ScriptOutcome& outcome, const ScriptOptions& o) {
    std::string text = o.script.string() + ": ";
    if (outcome.failed > 0) text += std::to_string(outcome.failed) + " of ";
    text += std::to_string(outcome.expectations) + " expectations " + (outcome.failed > 0 ? "failed" : "held");
    if (outcome.captures > 0) text += ", " + std::to_string(outcome.captures) + " captures in " + o.out_dir.string();
    return text;
}

// A capture may land neither on the script nor on a lesson or state file it reads.
std::vector<std::string> clashing_captures(const Script& script, const ScriptOptions& o) {
    std::vector<NamedPath> captures, inputs{{"the script", o.script}};
    for (const ScriptLine& line : script.lines) {
        const std::string on_line = " on line " + std::to_string(line.line);
        if (const auto* capture = std::get_if<Capture>(&line.action))
            captures.push_back({"the capture" + on_line, o.out_dir / capture->file});
        if (const auto* lesson = std::get_if<OpenLesson>(&line.action))
            inputs.push_back({"lesson" + on_line, lesson->file});
        if (const auto* state = std::get_if<LoadState>(&line.action))
            inputs.push_back({"state" + on_line, state->file});
    }
    std::vector<std::string> errors;
    check_output_paths(captures, inputs, errors);
    return errors;
}

int run_script_file(const ScriptOptions& o) {
    const ScriptParseResult parsed = load_script(o.script);
    if (!parsed.script) return report_bad_input("", parsed.errors);  // each one "FILE:LINE: ..."
    if (const auto clashes = clashing_captures(*parsed.script, o); !clashes.empty())
        return report_bad_input("shadelab script: ", clashes);

    std::string error;
    const std::unique_ptr<HeadlessLab> lab = HeadlessLab::create(parsed.script->size, find_shader_directory(), error,
                                                                 o.look);
    if (!lab) {
        std::cerr << "shadelab script: " << error << "\n";
        return kExitFailure;
    }
    const ScriptOutcome outcome = run_script(*parsed.script, *lab, o.out_dir, std::cerr);
    if (outcome.exit_code == kExitBadInput) return outcome.exit_code;
    (outcome.failed > 0 ? std::cerr : std::cout) << summary(outcome, o) << "\n";
    return outcome.exit_code;
}

}  // namespace

Subcommand add_script_command(CLI::App& shadelab) {
    return add_subcommand<ScriptArguments>(
        shadelab, "script", "run a test script: actions, input, captures, expectations", run_script_file);
}

}  // namespace shadelab
