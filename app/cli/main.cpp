// The shadelab command line (CLI11): the lab in a window from the app's own options, or one of the
// subcommands, each with its own options and generated --help.
#include "cli/check_lesson_command.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/handout_command.h"
#include "cli/new_lesson_command.h"
#include "cli/params_command.h"
#include "cli/record_command.h"
#include "cli/render_command.h"
#include "cli/script_command.h"
#include "cli/shots_command.h"
#include "cli/window_command.h"
#include "core/message_text.h"
#include "shadelab/version.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kDescription =
    "ShadeLab - an interactive lab for local lighting and shading models.\n"
    "Without a subcommand it opens the lab in a window (no display: it renders that view headless\n"
    "and prints the PNG's path). Ctrl+Q quits, F1 shows the keys.";

constexpr const char* kFooter =
    R"(Each subcommand has its own help: shadelab SUBCOMMAND --help (or all at once: --help-all).

Lesson steps: the arrow keys or page up / page down (a presenter remote); Tab hides the panels.
Progress is saved in $XDG_DATA_HOME/shadelab/progress.toml (default ~/.local/share/shadelab).
)";

// The app's own options (and words it could not place) belong to the window: before a
// subcommand's name they would be silently dropped.
std::vector<std::string> misplaced_words(const CLI::App& shadelab, const CLI::App& subcommand) {
    std::vector<std::string> words;
    for (const CLI::Option* option : shadelab.get_options())
        if (option->count() > 0) words.push_back(option->get_name());
    for (const std::string& word : shadelab.remaining(false)) words.push_back(word);
    std::vector<std::string> errors;
    for (const std::string& word : words)
        errors.push_back(shadelab::in_quotes(word) + " comes before '" + subcommand.get_name() + "': the options of " +
                         subcommand.get_name() + " come after its name (see shadelab " + subcommand.get_name() +
                         " --help)");
    return errors;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{kDescription, std::string(shadelab::kProgramName)};
    app.allow_extras();  // every word it cannot place is reported by us, with the others
    app.require_subcommand(0, 1);
    app.set_version_flag("--version", std::string("shadelab ") + SHADELAB_VERSION, "print the version and exit");
    app.set_help_all_flag("--help-all", "print this help and every subcommand's, then exit");
    app.footer(std::string(kFooter) + shadelab::kExitStatuses);
    const auto open_window = shadelab::add_window_options(app);
    const std::vector<shadelab::Subcommand> subcommands{
        shadelab::add_render_command(app),       shadelab::add_params_command(app),
        shadelab::add_check_lesson_command(app), shadelab::add_shots_command(app),
        shadelab::add_script_command(app),       shadelab::add_handout_command(app),
        shadelab::add_record_command(app),       shadelab::add_new_lesson_command(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // help, version
        const auto chosen = app.get_subcommands();
        const std::string command = chosen.empty() ? "" : " " + chosen.front()->get_name();
        std::cerr << "shadelab" << command << ": " << shadelab::escape_controls(e.what()) << " (see shadelab" << command
                  << " --help)\n";
        return shadelab::kExitBadInput;
    }
    for (const shadelab::Subcommand& subcommand : subcommands) {
        if (!subcommand.app->parsed()) continue;
        const auto misplaced = misplaced_words(app, *subcommand.app);
        if (!misplaced.empty()) return shadelab::report_bad_input("shadelab: ", misplaced);
        return subcommand.run();
    }
    return open_window();
}
