#include "cli/new_lesson_command.h"

#include "cli/exit_codes.h"
#include "core/atomic_file.h"
#include "core/message_text.h"
#include "lessons/step_writer.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

namespace shadelab {

namespace {

namespace fs = std::filesystem;

struct NewLessonOptions {
    fs::path file;
    std::string title;
};

// "intro-to_blinn.toml" -> "Intro to blinn": the title when none is given.
std::string title_from(const fs::path& file) {
    std::string title = file.stem().string();
    for (char& c : title)
        if (c == '-' || c == '_') c = ' ';
    if (!title.empty() && title[0] >= 'a' && title[0] <= 'z') title[0] = char(title[0] - 'a' + 'A');
    return title.empty() ? "A new lesson" : title;
}

class NewLessonArguments {
public:
    void add_to(CLI::App& app) {
        app.add_option("FILE", file_, "the lesson file to start (.toml; it must not exist yet)")
            ->type_name("FILE.toml");
        app.add_option("--title", title_, "the lesson's title (default: from the file name)")->type_name("TEXT");
    }
    NewLessonOptions read(const CLI::App& app, std::vector<std::string>& errors) const {
        report_left_over(app, "new-lesson takes one lesson file", errors);
        if (file_.empty()) {
            errors.push_back("name the lesson file to start (FILE.toml)");
            return {};
        }
        const fs::path file(file_);
        std::error_code error;
        if (file.extension() != ".toml")
            errors.push_back(in_quotes(file_) + " is not accepted: a lesson file's name ends in .toml");
        else if (fs::exists(fs::symlink_status(file, error)))
            errors.push_back(in_quotes(file_) + " already exists: new-lesson never overwrites a file (name a new one)");
        else if (auto unwritable = unwritable_name(file)) errors.push_back(*unwritable);
        return {file, title_.empty() ? title_from(file) : title_};
    }

private:
    std::string file_, title_;
};

int new_lesson(const NewLessonOptions& options) {
    // Keep: a file made since the check above is not overwritten either.
    if (auto error = write_file_atomically(options.file, new_lesson_toml(options.title), IfExists::Keep)) {
        std::cerr << "shadelab new-lesson: " << escape_controls(*error) << "\n";
        return kExitBadInput;
    }
    std::cout << "Started " << options.file.string() << ": add steps from the window (the Files group) and check it "
              << "with shadelab check-lesson\n";
    return kExitOk;
}

}  // namespace

Subcommand add_new_lesson_command(CLI::App& shadelab) {
    return add_subcommand<NewLessonArguments>(
        shadelab, "new-lesson",
        "start a lesson file with one step (never over an existing file; see lessons/README.md)", new_lesson);
}

}  // namespace shadelab
