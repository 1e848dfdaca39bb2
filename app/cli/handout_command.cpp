#include "cli/handout_command.h"

#include "cli/exit_codes.h"
#include "cli/handout_html.h"
#include "cli/render_command.h"
#include "core/atomic_file.h"
#include "core/png_io.h"
#include "lessons/lesson_parser.h"
#include "platform/headless_lab.h"

#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

constexpr const char* kAccepted = "accepted: LESSON.toml --out DIR [--size WxH] [--teacher-notes]";

struct HandoutOptions {
    fs::path lesson;
    fs::path out_dir;
    glm::ivec2 size{800, 600};
    bool teacher_notes = false;
};

HandoutOptions parse_handout_options(const std::vector<std::string>& args, std::vector<std::string>& errors) {
    HandoutOptions o;
    bool out_given = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const bool has_value = i + 1 < args.size();
        if (arg == "--teacher-notes") {
            o.teacher_notes = true;
        } else if (arg == "--out") {
            out_given = true;
            if (has_value && !args[i + 1].empty()) o.out_dir = args[++i];
            else errors.push_back("--out needs a folder (--out DIR)");
        } else if (arg == "--size") {
            if (!has_value) errors.push_back("--size needs a value: WxH, each side from 1 to " + std::to_string(kMaxImageSide));
            else if (auto size = parse_size(args[++i])) o.size = *size;
            else errors.push_back("--size '" + args[i] + "' is not accepted: expected WxH, each side from 1 to " +
                                  std::to_string(kMaxImageSide));
        } else if (arg.rfind("--", 0) == 0) {
            errors.push_back("unknown option '" + arg + "' for handout (" + kAccepted + ")");
        } else if (!o.lesson.empty()) {
            errors.push_back("handout takes one lesson file, got another: '" + arg + "' (" + kAccepted + ")");
        } else {
            o.lesson = arg;
        }
    }
    if (o.lesson.empty()) errors.push_back(std::string("handout needs a lesson file (") + kAccepted + ")");
    if (!out_given)
        errors.push_back("handout needs --out DIR");
    return o;
}

int report(const std::vector<std::string>& errors, int status) {
    for (const auto& e : errors) std::cerr << "shadelab handout: " << e << "\n";
    return status;
}

}  // namespace

int run_handout_command(const std::vector<std::string>& args) {
    std::vector<std::string> errors;
    const HandoutOptions o = parse_handout_options(args, errors);
    // The lesson is read and checked before anything is rendered, so bad input writes nothing.
    std::optional<Lesson> lesson;
    if (!o.lesson.empty()) {
        LessonLoadResult result = load_lesson(o.lesson);
        for (auto& e : result.errors) errors.push_back(std::move(e));
        lesson = std::move(result.lesson);
    }
    if (!errors.empty()) return report(errors, kExitBadInput);

    std::string error;
    const std::unique_ptr<HeadlessLab> lab = HeadlessLab::create(o.size, find_shader_directory(), error);
    if (!lab) return report({error}, kExitFailure);
    lab->view().ui.show_panel = false;   // the 3D view alone, as `shots` without --ui

    HandoutContent content{*lesson, {}, o.size, o.teacher_notes};
    for (std::size_t step = 0; step < lesson->steps.size(); ++step) {
        LabState state = apply_step(LabState{}, *lesson, step);
        std::string png = encode_png(lab->frame(state));
        if (png.empty()) return report({"cannot encode the PNG of step " + std::to_string(step + 1)}, kExitFailure);
        content.step_pngs.push_back(std::move(png));
    }

    std::error_code ignored;
    fs::create_directories(o.out_dir, ignored);   // a failure shows in the write's message
    const fs::path out = o.out_dir / (o.lesson.stem().string() + ".html");
    const std::string html = handout_html(content);
    if (auto e = write_file_atomically(out, html)) return report({*e}, kExitBadInput);
    std::cout << "wrote " << out.string() << ": " << lesson->steps.size() << " steps, " << html.size() / 1024
              << " KiB" << (o.teacher_notes ? ", with teacher notes" : "") << "\n";
    return kExitOk;
}

}  // namespace shadelab
