#include "cli/command_line.h"

#include "cli/exit_codes.h"
#include "core/message_text.h"
#include "lessons/suggest.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace shadelab {

TextOption::TextOption(std::string name, std::string type, std::string accepted)
    : name_(std::move(name)), type_(std::move(type)), accepted_(std::move(accepted)) {}

void TextOption::add_to(CLI::App& app, const std::string& description, const std::string& group) {
    app.add_option(name_, texts_, description)
        ->type_name(type_)
        ->expected(0, 1)           // without a value: "" (get_flag_value's empty default)
        ->allow_extra_args(false)  // one value each time, the next word is not a second one
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->group(group);
}

std::string TextOption::needs_value() const { return name_ + " needs a value: " + accepted_; }

std::optional<std::string> TextOption::value(std::vector<std::string>& errors) const {
    if (texts_.empty()) return std::nullopt;
    if (texts_.back().empty()) {
        errors.push_back(needs_value());
        return std::nullopt;
    }
    return texts_.back();
}

std::vector<std::string> TextOption::values(std::vector<std::string>& errors) const {
    std::vector<std::string> given;
    for (const std::string& text : texts_) {
        if (text.empty()) errors.push_back(needs_value());
        else given.push_back(text);
    }
    return given;
}

std::string TextOption::not_accepted(const std::string& text) const {
    return name_ + " " + in_quotes(text) + " is not accepted: expected " + accepted_;
}

namespace {

bool is_option_word(const std::string& word) { return word.size() > 1 && word[0] == '-'; }

// The options that choose what app does: named ones, the help and version flags aside.
std::vector<const CLI::Option*> listed_options(const CLI::App& app) {
    std::vector<const CLI::Option*> options;
    for (const CLI::Option* option : app.get_options()) {
        const std::string name = option->get_name();
        const bool named = option->nonpositional() && !option->get_lnames().empty();
        if (named && name.rfind("--help", 0) != 0 && name != "--version") options.push_back(option);
    }
    return options;
}

std::string long_name(const CLI::Option* option) { return "--" + option->get_lnames().front(); }

// "--out DIR, --size WxH, --teacher-notes".
std::string accepted_options(const CLI::App& app) {
    std::string text;
    for (const CLI::Option* option : listed_options(app)) {
        text += (text.empty() ? "" : ", ") + long_name(option);
        if (!option->get_type_name().empty()) text += " " + option->get_type_name();
    }
    return text;
}

}  // namespace

std::string unknown_option(const CLI::App& app, const std::string& word) {
    const std::string option = word.substr(0, word.find('='));  // --name=value names --name
    std::vector<std::string> names;
    for (const CLI::Option* listed : listed_options(app)) names.push_back(long_name(listed));
    const std::string command = app.get_name() == kProgramName ? "" : " for " + app.get_name();
    if (names.empty())
        return "unknown option " + in_quotes(option) + command + " (" + app.get_name() + " takes no options)";
    return "unknown option " + in_quotes(option) + command + " (" + did_you_mean(option, names) +
           "accepted: " + accepted_options(app) + ")";
}

std::vector<LeftOver> left_over(const CLI::App& app) {
    const std::vector<std::string> words = app.remaining();
    std::vector<LeftOver> left;
    for (std::size_t i = 0; i < words.size(); ++i) {
        left.push_back({words[i], is_option_word(words[i])});
        const bool value_attached = words[i].find('=') != std::string::npos;
        if (left.back().option && !value_attached && i + 1 < words.size() && !is_option_word(words[i + 1])) ++i;
    }
    return left;
}

void report_left_over(const CLI::App& app, std::string_view stray, std::vector<std::string>& errors) {
    for (const LeftOver& left : left_over(app))
        errors.push_back(left.option ? unknown_option(app, left.word)
                                     : in_quotes(left.word) + " is not accepted: " + std::string(stray));
}

CLI::App* add_command_app(CLI::App& shadelab, const std::string& name, const std::string& description) {
    CLI::App* app = shadelab.add_subcommand(name, description);
    app->allow_extras();
    app->set_help_all_flag();  // inherited from shadelab, where it lists every subcommand's help
    app->footer(kExitStatuses);
    return app;
}

int report_bad_input(std::string_view prefix, const std::vector<std::string>& errors) {
    // Every value a message echoes is already shown escaped; this also covers the file names and
    // library messages inside them, so no line can act on the terminal.
    for (const std::string& error : errors) std::cerr << prefix << escape_controls(error) << "\n";
    return kExitBadInput;
}

}  // namespace shadelab
