#include "cli/script_command.h"

#include "cli/exit_codes.h"
#include "cli/script_parser.h"
#include "cli/script_runner.h"
#include "render/shader_program.h"

#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

struct ScriptOptions {
    fs::path script;
    fs::path out_dir = ".";
};

ScriptOptions parse_script_options(const std::vector<std::string>& args, std::vector<std::string>& errors) {
    ScriptOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--out-dir" && i + 1 < args.size()) {
            o.out_dir = args[++i];
        } else if (args[i].rfind("--", 0) == 0) {
            errors.push_back("unknown option '" + args[i] + "' for script (accepted: --out-dir DIR)");
        } else if (o.script.empty()) {
            o.script = args[i];
        } else {
            errors.push_back("script takes one script file, not also '" + args[i] + "'");
        }
    }
    if (o.script.empty()) errors.push_back("script needs a script file (see tests/scripts/README.md)");
    return o;
}

std::string summary(const ScriptOutcome& outcome, const ScriptOptions& o) {
    std::string text = o.script.string() + ": ";
    if (outcome.failed > 0) text += std::to_string(outcome.failed) + " of ";
    text += std::to_string(outcome.expectations) + " expectations " + (outcome.failed > 0 ? "failed" : "held");
    if (outcome.captures > 0) text += ", " + std::to_string(outcome.captures) + " captures in " + o.out_dir.string();
    return text;
}

}  // namespace

int run_script_command(const std::vector<std::string>& args) {
    std::vector<std::string> errors;
    const ScriptOptions o = parse_script_options(args, errors);
    if (!errors.empty()) {
        for (const auto& e : errors) std::cerr << "shadelab script: " << e << "\n";
        return kExitBadInput;
    }
    const ScriptParseResult parsed = load_script(o.script);
    if (!parsed.script) {
        for (const auto& e : parsed.errors) std::cerr << e << "\n";
        return kExitBadInput;
    }

    std::string error;
    const std::unique_ptr<HeadlessLab> lab = HeadlessLab::create(parsed.script->size, find_shader_directory(), error);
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

}  // namespace shadelab
