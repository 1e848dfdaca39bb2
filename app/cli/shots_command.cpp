#include "cli/shots_command.h"

#include "cli/exit_codes.h"
#include "cli/lab_options.h"
#include "cli/output_paths.h"
#include "core/message_text.h"
#include "core/output_files.h"
#include "core/png_io.h"
#include "lessons/lesson_parser.h"
#include "platform/headless_lab.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <future>
#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

struct ShotsOptions {
    std::vector<fs::path> lessons;
    fs::path out_dir;
    glm::ivec2 size{800, 600};
    bool ui = false;
    Look look;
};

// What CLI11 fills for `shots`, and how it becomes ShotsOptions.
class ShotsArguments {
public:
    void add_to(CLI::App& app) {
        app.add_option("LESSON", lessons_, "the lesson files (.toml)")->type_name("FILE.toml");
        out_dir_.add_to(app, "the folder for the PNGs (needed)", "Options");
        size_.add_to(app, "image size", "Options");
        app.add_flag("--ui", ui_, "also draw both panels: the lesson pane at that step, and the controls");
        look_.add_to(app);
    }
    ShotsOptions read(const CLI::App& app, std::vector<std::string>& errors) const {
        report_left_over(app, "shots takes lesson files and options", errors);
        ShotsOptions o{{lessons_.begin(), lessons_.end()}, {}, size_.read(errors), ui_, look_.read({}, errors)};
        if (const auto out_dir = out_dir_.value(errors)) o.out_dir = *out_dir;
        if (o.lessons.empty()) errors.push_back("shots needs at least one lesson file (.toml)");
        if (!out_dir_.given()) errors.push_back("shots needs --out-dir DIR");
        return o;
    }

private:
    std::vector<std::string> lessons_;
    TextOption out_dir_{"--out-dir", "DIR", "a folder for the PNGs (DIR)"};
    SizeOption size_{{800, 600}};
    bool ui_ = false;
    LookOptions look_;
};

std::string shot_name(const fs::path& lesson, std::size_t step) {
    const std::string number = std::to_string(step + 1);
    return lesson.stem().string() + "-step" + (number.size() < 2 ? "0" : "") + number + ".png";
}

// The shots are named after the lesson's file name, so two lessons of one name (from two folders,
// or one lesson given twice) would write the same files: one line for each that would.
void check_shot_names(const std::vector<fs::path>& lessons, std::vector<std::string>& errors) {
    for (std::size_t i = 0; i < lessons.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) {
            if (lessons[i].stem() != lessons[j].stem()) continue;
            const std::string both = in_quotes(lessons[j].string()) + " and " + in_quotes(lessons[i].string());
            errors.push_back(same_file(lessons[i], lessons[j])
                                 ? in_quotes(lessons[i].string()) + " is given twice"
                                 : both + " would both write " + shown(shot_name(lessons[i], 0)) +
                                       " and the shots after it (give lessons of different file names, or "
                                       "run shots once for each folder)");
            break;
        }
}

int run_shots(const ShotsOptions& o) {
    std::vector<std::string> errors;
    check_shot_names(o.lessons, errors);
    // Every lesson is read and checked before the first shot, so bad input writes nothing.
    std::vector<Lesson> lessons;
    for (const fs::path& file : o.lessons) {
        LessonLoadResult result = load_lesson(file);
        for (auto& e : result.errors) errors.push_back(std::move(e));
        if (result.lesson) lessons.push_back(std::move(*result.lesson));
    }
    if (!errors.empty()) return report_bad_input("shadelab shots: ", errors);

    std::string error;
    const std::unique_ptr<HeadlessLab> lab = HeadlessLab::create(o.size, find_shader_directory(), error, o.look);
    if (!lab) {
        std::cerr << "shadelab shots: " << error << "\n";
        return kExitFailure;
    }
    lab->view().ui.show_panel = o.ui;

    const auto start = std::chrono::steady_clock::now();
    OutputFiles outputs;  // the folder is made only now, and everything goes if a shot fails
    const auto failed = [&](const std::string& e) {
        outputs.remove_all();
        return report_bad_input("shadelab shots: ", {e});
    };
    if (auto e = outputs.create_folder(o.out_dir)) return failed(*e);
    // Encoding a PNG takes longer than rendering the step, so each shot is encoded on a second
    // thread while the next one renders, and written when that is done.
    std::future<std::string> encoding;
    fs::path encoding_out;
    const auto write_encoded = [&]() -> std::optional<std::string> {
        if (!encoding.valid()) return std::nullopt;
        const std::string png = encoding.get();
        if (png.empty()) return escape_controls(encoding_out.string()) + ": cannot encode the PNG";
        return outputs.write(encoding_out, png);
    };
    int shots = 0;
    for (std::size_t l = 0; l < lessons.size(); ++l)
        for (std::size_t step = 0; step < lessons[l].steps.size(); ++step) {
            LabState state = apply_step(LabState{}, lessons[l], step);
            if (o.ui) lab->open_lesson(lessons[l], LessonOptions{std::nullopt, step, false}, state);  // its pane too
            Image shot = o.ui ? lab->settled_frame(state) : lab->frame(state);
            if (auto e = write_encoded()) return failed(*e);
            encoding = std::async(std::launch::async, [image = std::move(shot)] { return encode_png(image); });
            encoding_out = o.out_dir / shot_name(o.lessons[l], step);
            ++shots;
        }
    if (auto e = write_encoded()) return failed(*e);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << shots << " shots of " << lessons.size() << " lessons in " << escape_controls(o.out_dir.string())
              << ": " << seconds << " s, " << 1000.0 * seconds / std::max(shots, 1) << " ms a shot at " << o.size.x
              << "x" << o.size.y << "\n";
    return kExitOk;
}

}  // namespace

Subcommand add_shots_command(CLI::App& shadelab) {
    return add_subcommand<ShotsArguments>(shadelab, "shots",
                                          "render every step of each lesson to DIR/LESSON-stepNN.png", run_shots);
}

}  // namespace shadelab
