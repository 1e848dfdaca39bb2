#include "cli/shots_command.h"

#include "cli/exit_codes.h"
#include "cli/render_command.h"
#include "core/png_io.h"
#include "lessons/lesson_parser.h"
#include "platform/headless_lab.h"

#include <chrono>
#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

struct ShotsOptions {
    std::vector<fs::path> lessons;
    fs::path out_dir;
    glm::ivec2 size{800, 600};
    bool ui = false;
};

ShotsOptions parse_shots_options(const std::vector<std::string>& args, std::vector<std::string>& errors) {
    ShotsOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const bool has_value = i + 1 < args.size();
        if (args[i] == "--ui") {
            o.ui = true;
        } else if (args[i] == "--out-dir" && has_value) {
            o.out_dir = args[++i];
        } else if (args[i] == "--size" && has_value) {
            if (auto size = parse_size(args[++i])) o.size = *size;
            else errors.push_back("--size '" + args[i] + "' is not accepted: expected WxH, each side from 1 to " +
                                  std::to_string(kMaxImageSide));
        } else if (args[i].rfind("--", 0) == 0) {
            errors.push_back("unknown option '" + args[i] + "' for shots (accepted: --out-dir DIR, --size WxH, --ui)");
        } else {
            o.lessons.emplace_back(args[i]);
        }
    }
    if (o.lessons.empty()) errors.push_back("shots needs at least one lesson file (.toml)");
    if (o.out_dir.empty()) errors.push_back("shots needs --out-dir DIR");
    return o;
}

std::string shot_name(const fs::path& lesson, std::size_t step) {
    const std::string number = std::to_string(step + 1);
    return lesson.stem().string() + "-step" + (number.size() < 2 ? "0" : "") + number + ".png";
}

}  // namespace

int run_shots_command(const std::vector<std::string>& args) {
    std::vector<std::string> errors;
    const ShotsOptions o = parse_shots_options(args, errors);
    // Every lesson is read and checked before the first shot, so bad input writes nothing.
    std::vector<Lesson> lessons;
    for (const fs::path& file : o.lessons) {
        LessonLoadResult result = load_lesson(file);
        for (auto& e : result.errors) errors.push_back(std::move(e));
        if (result.lesson) lessons.push_back(std::move(*result.lesson));
    }
    if (!errors.empty()) {
        for (const auto& e : errors) std::cerr << "shadelab shots: " << e << "\n";
        return kExitBadInput;
    }
    std::error_code ignored;
    fs::create_directories(o.out_dir, ignored);

    std::string error;
    const std::unique_ptr<HeadlessLab> lab = HeadlessLab::create(o.size, find_shader_directory(), error);
    if (!lab) {
        std::cerr << "shadelab shots: " << error << "\n";
        return kExitFailure;
    }
    lab->view().ui.show_panel = o.ui;

    const auto start = std::chrono::steady_clock::now();
    int shots = 0;
    for (std::size_t l = 0; l < lessons.size(); ++l)
        for (std::size_t step = 0; step < lessons[l].steps.size(); ++step) {
            LabState state = apply_step(LabState{}, lessons[l], step);
            if (o.ui) lab->open_lesson(lessons[l], LessonOptions{std::nullopt, step, false}, state);   // its pane too
            const fs::path out = o.out_dir / shot_name(o.lessons[l], step);
            if (auto e = write_png(out, o.ui ? lab->settled_frame(state) : lab->frame(state))) {
                std::cerr << "shadelab shots: " << *e << "\n";
                return kExitBadInput;
            }
            ++shots;
        }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << shots << " shots of " << lessons.size() << " lessons in " << o.out_dir.string() << ": " << seconds
              << " s, " << 1000.0 * seconds / std::max(shots, 1) << " ms a shot at " << o.size.x << "x" << o.size.y
              << "\n";
    return kExitOk;
}

}  // namespace shadelab
