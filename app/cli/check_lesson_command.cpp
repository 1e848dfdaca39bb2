#include "cli/check_lesson_command.h"

#include "cli/exit_codes.h"
#include "core/message_text.h"
#include "lessons/lesson_parser.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace shadelab {

namespace {

// What CLI11 fills for `check-lesson`: the files.
class CheckLessonArguments {
public:
    void add_to(CLI::App& app) {
        app.add_option("FILE", files_, "the lesson files (.toml) to check")->type_name("FILE.toml");
    }
    std::vector<std::string> read(const CLI::App& app, std::vector<std::string>& errors) const {
        report_left_over(app, "check-lesson takes lesson files", errors);
        if (files_.empty()) errors.push_back("name at least one lesson file (.toml)");
        return files_;
    }

private:
    std::vector<std::string> files_;
};

int check_lessons(const std::vector<std::string>& files) {
    bool all_good = true;
    for (const std::string& file : files) {
        const LessonLoadResult result = load_lesson(file);
        if (result.lesson) {
            std::cout << escape_controls(file) << ": ok, " << result.lesson->steps.size() << " steps ("
                      << shown(result.lesson->title) << ")\n";
            continue;
        }
        all_good = false;
        for (const std::string& error : result.errors) std::cerr << escape_controls(error) << "\n";
    }
    return all_good ? kExitOk : kExitBadInput;
}

}  // namespace

Subcommand add_check_lesson_command(CLI::App& shadelab) {
    return add_subcommand<CheckLessonArguments>(shadelab, "check-lesson",
                                                "validate lesson files, every problem as FILE:LINE:COLUMN: (see "
                                                "lessons/FORMAT.md)",
                                                check_lessons);
}

}  // namespace shadelab
