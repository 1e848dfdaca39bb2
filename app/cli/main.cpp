// The shadelab command line: dispatches to the subcommands, or opens the lab.
#include "cli/check_lesson_command.h"
#include "cli/exit_codes.h"
#include "cli/handout_command.h"
#include "cli/params_command.h"
#include "cli/render_command.h"
#include "cli/script_command.h"
#include "cli/shots_command.h"
#include "core/params.h"
#include "lessons/progress.h"
#include "platform/window.h"
#include "shadelab/version.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage = R"(ShadeLab - an interactive lab for local lighting and shading models

Usage:
  shadelab [--lesson FILE [--step N]] [--set KEY=VALUE]... [--state FILE] [look] [window options]
                                    open the lab in a window (no display: render it headless instead)
  shadelab render [--lesson FILE | --state FILE] [--step N] [--set KEY=VALUE]... [--size WxH] [--plain]
                  [--pick X,Y] [--report FILE.json] [--ui] [look] [--shaders DIR] --out FILE.png
  shadelab params                   list every state parameter, its values and meaning
  shadelab check-lesson FILE...     validate lesson files (see lessons/FORMAT.md)
  shadelab shots LESSON... --out-dir DIR [--size WxH] [--ui]
                                    render every step of each lesson to DIR/LESSON-stepNN.png
  shadelab script FILE [--out-dir DIR]
                                    run a test script: actions, input, captures, expectations
                                    (see tests/scripts/README.md)
  shadelab handout LESSON --out DIR [--size WxH] [--teacher-notes]
                                    write DIR/LESSON.html: each step's text beside its picture
  shadelab --help | --version

render:
  --lesson FILE     a lesson (.toml): the state of its step N, and its pane with --ui
  --state FILE      a file of KEY=VALUE lines ('#' starts a comment), or a lesson (.toml)
  --step N          with a lesson: its step N (default 1; in the window: where you left off)
  --set KEY=VALUE   set one parameter (repeatable; applied last)
  --size WxH        image size, default 800x600, at most 8192 on a side
  --plain           only the lit surface over the background, no overlays
  --ui              also draw the panels and readout, exactly as the window shows them
  --pick X,Y        pick the pixel at column X, row Y (origin top-left)
  --report FILE     write the readout at the pick as JSON (needs --pick)
  --shaders DIR     load the GLSL files from DIR (also: SHADELAB_SHADERS)
  --out FILE.png    where to write the image

look (window and render --ui):
  --present         classroom mode: high contrast, UI scale 1.5, fullscreen in the window
  --ui-scale F      fonts and panels F times larger (0.5 to 4)
  --high-contrast   white on black, bright frames
  --teacher-notes   show each lesson step's notes for the teacher

window (Ctrl+Q quits, F1 shows the keys):
  --size WxH             window size, default 1440x900
  --fullscreen           start fullscreen (F11 toggles)
  --benchmark-frames N   render N frames without vsync, print the frames per second, exit
  --screenshot FILE.png  save the window's first settled frame and exit
  --save-state FILE      write the lab state (KEY=VALUE lines) there on exit

Lesson steps: the arrow keys or page up / page down (a presenter remote); Tab hides the panels.
Progress is saved in $XDG_DATA_HOME/shadelab/progress.toml (default ~/.local/share/shadelab).

Exit status: 0 success, 1 failure (no OpenGL context, shader error, a failed script
expectation), 2 bad input.
)";

// Without a display, the state the window would open with is rendered headless, with the panels,
// and its path printed.
int render_instead_of_window(shadelab::RenderOptions options, glm::ivec2 size) {
    std::cout << "shadelab: no display (DISPLAY is not set): rendering what the window would show, headless\n";
    const char* cache = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    const std::filesystem::path folder = cache && *cache ? std::filesystem::path(cache) / "shadelab"
                                         : home && *home ? std::filesystem::path(home) / ".cache" / "shadelab"
                                                         : std::filesystem::temp_directory_path() / "shadelab";
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    options.ui = true;
    options.size = size;
    options.out = folder / "window.png";
    const int status = shadelab::render_to_files(options);
    if (status == shadelab::kExitOk) std::cout << options.out.string() << "\n";
    return status;
}

// shadelab [--lesson FILE [--step N]] [--set KEY=VALUE]... [--state FILE] [presenter options] [window options]
int open_lab(const std::vector<std::string>& args) {
    shadelab::WindowOptions window;
    std::vector<std::string> state_args, errors;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const bool has_value = i + 1 < args.size();
        if (args[i] == "--benchmark-frames" && has_value) {
            const auto n = shadelab::parse_int(args[++i]);
            if (!n || *n < 1) errors.push_back("--benchmark-frames '" + args[i] + "' is not accepted: expected a positive integer");
            else window.benchmark_frames = *n;
        } else if (args[i] == "--size" && has_value) {
            const auto size = shadelab::parse_size(args[++i]);
            if (!size) errors.push_back("--size '" + args[i] + "' is not accepted: expected WxH (for example 1280x720)");
            else window.size = *size;
        } else if (args[i] == "--screenshot" && has_value) {
            window.screenshot = args[++i];
        } else if (args[i] == "--save-state" && has_value) {
            window.save_state = args[++i];
        } else if (args[i] == "--fullscreen") {
            window.fullscreen = true;
        } else if (args[i] == "--present" || args[i] == "--high-contrast" || args[i] == "--teacher-notes") {
            state_args.push_back(args[i]);
        } else if ((args[i] == "--set" || args[i] == "--state" || args[i] == "--step" || args[i] == "--shaders" ||
                    args[i] == "--lesson" || args[i] == "--ui-scale") &&
                   has_value) {
            state_args.push_back(args[i]);
            state_args.push_back(args[++i]);
        } else {
            errors.push_back("unknown option '" + args[i] + "' (see shadelab --help)");
        }
    }
    state_args.insert(state_args.end(), {"--out", "unused.png"});
    // The first view: a point already picked, so the five vectors and their numbers show at once.
    shadelab::LabState first_view;
    first_view.pick = shadelab::Pick{true, glm::normalize(glm::vec3(0.35f, 0.3f, 0.88f))};
    const shadelab::RenderOptions options = shadelab::parse_render_options(state_args, errors, first_view);
    if (!errors.empty()) {
        for (const auto& e : errors) std::cerr << "shadelab: " << e << "\n";
        return shadelab::kExitBadInput;
    }
    if (!shadelab::display_available()) return render_instead_of_window(options, window.size);
    window.shaders = options.shaders;
    window.look = options.look;
    window.fullscreen = window.fullscreen || options.present;
    window.lesson = options.lesson;
    window.lesson_options = shadelab::LessonOptions{shadelab::default_progress_file(), options.step, options.teacher_notes};
    window.assignments = options.assignments;
    return shadelab::run_window(options.state, window);
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || (args[0].rfind("--", 0) == 0 && args[0] != "--help" && args[0] != "--version"))
        return open_lab(args);
    const std::string& command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kUsage;
        return shadelab::kExitOk;
    }
    if (command == "--version") {
        std::cout << "shadelab " << SHADELAB_VERSION << "\n";
        return shadelab::kExitOk;
    }
    if (command == "render") return shadelab::run_render_command(rest);
    if (command == "params") return shadelab::run_params_command();
    if (command == "check-lesson") return shadelab::run_check_lesson_command(rest);
    if (command == "shots") return shadelab::run_shots_command(rest);
    if (command == "script") return shadelab::run_script_command(rest);
    if (command == "handout") return shadelab::run_handout_command(rest);
    std::cerr << "shadelab: unknown command '" << command
              << "' (accepted: render, params, check-lesson, shots, script, handout, --help, --version)\n";
    return shadelab::kExitBadInput;
}
