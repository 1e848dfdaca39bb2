// The CLI11 plumbing every shadelab command shares. Values are read as text and checked by our
// own parsers, whose messages say what is accepted; CLI11 only places the words. Everything that
// is wrong is collected, one line per problem, instead of stopping at the first.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace shadelab {

// The main app's name; a subcommand's app is named for the subcommand.
inline constexpr std::string_view kProgramName = "shadelab";

// The exit statuses of every command, for the end of its help (cli/exit_codes.h).
inline constexpr const char* kExitStatuses =
    "Exit status: 0 success, 1 failure (no OpenGL context, shader error, a failed script\n"
    "expectation), 2 bad input (one line per problem on stderr).";

// An option that takes a value, kept as text: each time it is given, one entry. CLI11 lets it go
// without its value (expected(0, 1)), so a missing value is one more problem among the others
// instead of the end of parsing. It must stay where it is once added: CLI11 writes into it.
class TextOption {
public:
    // type names the value in the help ("WxH"); accepted says what is accepted, in the messages
    // "NAME needs a value: ACCEPTED" and "NAME 'TEXT' is not accepted: expected ACCEPTED".
    TextOption(std::string name, std::string type, std::string accepted);
    TextOption(const TextOption&) = delete;
    TextOption& operator=(const TextOption&) = delete;

    void add_to(CLI::App& app, const std::string& description, const std::string& group);

    // The value given last; nullopt when not given, or given without a value (one line in errors).
    std::optional<std::string> value(std::vector<std::string>& errors) const;
    // Every value, in order (a repeatable option: --set); each one given without a value is a line in errors.
    std::vector<std::string> values(std::vector<std::string>& errors) const;
    bool given() const { return !texts_.empty(); }

    std::string not_accepted(const std::string& text) const;

private:
    std::string needs_value() const;
    std::string name_, type_, accepted_;
    std::vector<std::string> texts_;  // "" for a time it came without a value
};

// A word CLI11 could not place (every app allows extras): an unknown option, or another word.
struct LeftOver {
    std::string word;
    bool option = false;
};
// In order. The word right after an unknown option is taken as its value and left out.
std::vector<LeftOver> left_over(const CLI::App& app);

// "unknown option '--sise' for render (did you mean '--size'? accepted: --lesson FILE, ...)", all
// the options of app but help and version.
std::string unknown_option(const CLI::App& app, const std::string& word);

// Each left-over word one line in errors: unknown_option(), or "'WORD' is not accepted: STRAY".
void report_left_over(const CLI::App& app, std::string_view stray, std::vector<std::string>& errors);

// Prints each error after prefix ("shadelab render: "); returns the exit status for bad input.
int report_bad_input(std::string_view prefix, const std::vector<std::string>& errors);

// A subcommand added to the shadelab app. Once the command line is parsed and this subcommand was
// chosen, run checks what was given (exit status 2 and one line per problem) and does the work.
struct Subcommand {
    CLI::App* app;             // owned by the shadelab app
    std::function<int()> run;  // returns the exit status
};

// A subcommand's app in the shadelab app, which keeps the words it cannot place (report_left_over).
CLI::App* add_command_app(CLI::App& shadelab, const std::string& name, const std::string& description);

// Adds the subcommand NAME with the options of Arguments, which has `void add_to(CLI::App&)` and
// `Options read(const CLI::App&, std::vector<std::string>& errors) const`. Once chosen, it reads
// them and, when nothing is wrong, returns run(options); else each problem is a line after
// "shadelab NAME: " and the status is 2.
template <class Arguments, class Run>
Subcommand add_subcommand(CLI::App& shadelab, const std::string& name, const std::string& description, Run run) {
    CLI::App* app = add_command_app(shadelab, name, description);
    auto arguments = std::make_shared<Arguments>();
    arguments->add_to(*app);
    return {app, [app, arguments, run, prefix = std::string(kProgramName) + " " + name + ": "] {
                std::vector<std::string> errors;
                const auto options = arguments->read(*app, errors);
                if (!errors.empty()) return report_bad_input(prefix, errors);
                return run(options);
            }};
}

}  // namespace shadelab
