#include "cli/handout_command.h"

#include "cli/exit_codes.h"
#include "cli/handout_html.h"
#include "cli/handout_images.h"
#include "cli/lab_options.h"
#include "core/message_text.h"
#include "core/output_files.h"
#include "core/png_io.h"
#include "lessons/lesson_parser.h"
#include "platform/headless_lab.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

struct HandoutOptions {
    fs::path lesson;
    fs::path out_dir;
    glm::ivec2 size{800, 600};
    bool teacher_notes = false;
    Look look;
    Paper paper = Paper::A4;
    std::vector<std::string> assignments;  // --set, over each step's state
};

// What CLI11 fills for `handout`, and how it becomes HandoutOptions.
class HandoutArguments {
public:
    void add_to(CLI::App& app) {
        app.add_option("LESSON", lesson_, "the lesson file (.toml)")->type_name("FILE.toml");
        out_dir_.add_to(app, "the folder to write LESSON.html to (needed)", "Options");
        size_.add_to(app, "the size of each step's picture", "Options");
        paper_.add_to(app, "a4 (default) or letter: the paper the handout is laid out for", "Options");
        set_.add_to(app);
        add_teacher_notes_flag(app, teacher_notes_);
        look_.add_to(app);
        // On paper the look's defaults are not a picture's (read below).
        app.get_option("--theme")->description("light (default: white, little toner), dark or high-contrast");
        app.get_option("--ui-scale")
            ->description("fonts, labels and lines F times larger (0.5 to 4; default: the smallest text of a picture "
                          "prints at 6.5 pt)");
    }
    HandoutOptions read(const CLI::App& app, std::vector<std::string>& errors) const {
        report_left_over(app, "handout takes one lesson file (see shadelab handout --help)", errors);
        HandoutOptions o{lesson_, {}, size_.read(errors), teacher_notes_, look_.read({}, errors), Paper::A4, {}};
        // For paper: the light theme, and labels scaled to the printed size of the picture.
        if (!look_.theme_given()) o.look.theme = Theme::Light;
        if (!o.look.ui_scale) o.look.ui_scale = printed_ui_scale(o.size.x);
        if (const auto text = paper_.value(errors)) {
            if (const auto paper = parse_paper(*text)) o.paper = *paper;
            else errors.push_back(paper_.not_accepted(*text));
        }
        o.assignments = set_.values(errors);
        LabState probe;  // each assignment checked once here, before any step is rendered
        apply_assignments(probe, o.assignments, errors);
        if (const auto out_dir = out_dir_.value(errors)) o.out_dir = *out_dir;
        if (o.lesson.empty()) errors.push_back("handout needs a lesson file (LESSON.toml)");
        if (!out_dir_.given()) errors.push_back("handout needs --out DIR");
        return o;
    }

private:
    std::string lesson_;
    TextOption out_dir_{"--out", "DIR", "a folder for the handout (DIR)"};
    SizeOption size_{{800, 600}};
    TextOption paper_{"--paper", "a4|letter", "a4 or letter"};
    SetOption set_;
    bool teacher_notes_ = false;
    LookOptions look_;
};

int report(const std::vector<std::string>& errors, int status) {
    for (const auto& e : errors) std::cerr << "shadelab handout: " << escape_controls(e) << "\n";
    return status;
}

int run_handout(const HandoutOptions& o) {
    // The lesson is read and checked before anything is rendered, so bad input writes nothing.
    const LessonLoadResult loaded = load_lesson(o.lesson);
    if (!loaded.lesson) return report(loaded.errors, kExitBadInput);
    const Lesson& lesson = *loaded.lesson;

    std::vector<LabState> states;
    std::vector<std::string> errors;
    for (std::size_t step = 0; step < lesson.steps.size(); ++step) {
        LabState state = apply_step(LabState{}, lesson, step);
        std::vector<std::string> problems;
        apply_assignments(state, o.assignments, problems);
        for (const auto& p : problems) errors.push_back("step " + std::to_string(step + 1) + " with --set: " + p);
        states.push_back(state);
    }
    if (!errors.empty()) return report(errors, kExitBadInput);

    std::string error;
    const std::unique_ptr<HeadlessLab> lab = HeadlessLab::create(o.size, find_shader_directory(), error, o.look);
    if (!lab) return report({error}, kExitFailure);
    lab->view().ui.show_panel = false;  // the 3D view alone, as `shots` without --ui

    HandoutContent content{
        lesson,
        {},
        o.size,
        o.teacher_notes,
        [&](const std::string& url, std::string& problem) { return embed_lesson_image(o.lesson, url, problem); },
        o.paper};
    for (std::size_t step = 0; step < states.size(); ++step) {
        std::string png = encode_png(lab->frame(states[step]));
        if (png.empty()) return report({"cannot encode the PNG of step " + std::to_string(step + 1)}, kExitFailure);
        content.step_pngs.push_back(std::move(png));
    }

    std::vector<std::string> notes;
    const std::string html = handout_html(content, notes);
    for (const std::string& note : notes)
        std::cerr << "shadelab handout: warning: " << escape_controls(o.lesson.string()) << ": "
                  << escape_controls(note) << "\n";
    const fs::path out = o.out_dir / (o.lesson.stem().string() + ".html");
    OutputFiles outputs;  // a failed write takes back the folder made for it too
    std::optional<std::string> failed = outputs.create_folder(o.out_dir);
    if (!failed) failed = outputs.write(out, html);
    if (auto e = failed) {
        outputs.remove_all();
        return report({*e}, kExitBadInput);
    }
    std::cout << "wrote " << escape_controls(out.string()) << ": " << lesson.steps.size() << " steps, "
              << html.size() / 1024 << " KiB" << (o.teacher_notes ? ", with teacher notes" : "") << "\n";
    return kExitOk;
}

}  // namespace

Subcommand add_handout_command(CLI::App& shadelab) {
    return add_subcommand<HandoutArguments>(
        shadelab, "handout", "write DIR/LESSON.html: each step's text beside its picture, for print", run_handout);
}

}  // namespace shadelab
