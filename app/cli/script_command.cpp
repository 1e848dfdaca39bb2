#include "cli/script_command.h"

#include "cli/exit_codes.h"
#include "cli/lab_options.h"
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

int run_script_file(const ScriptOptions& o) {
    const ScriptParseResult parsed = load_script(o.script);
    if (!parsed.script) return report_bad_input("", parsed.errors);  // each one "FILE:LINE: ..."

    std::string error;
    const std::unique_ptr<HeadlessLab> lab = HeadlessLab::create(parsed.script->size, find_shader_directory(), error,
                                                                 o.look);
    if (!lab) {
        std::cerr << "shadelab script: " << error << "\n";
        return kExitFailure;
    }
    std::error_code ignored;
    fs::create_directories(o.out_dir, ignored);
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
