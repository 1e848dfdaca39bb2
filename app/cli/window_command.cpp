#include "cli/window_command.h"

#include "cli/exit_codes.h"
#include "cli/lab_options.h"
#include "cli/render_command.h"
#include "core/export_paths.h"
#include "core/message_text.h"
#include "core/params.h"
#include "lessons/progress.h"
#include "platform/window.h"

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

const std::string kWindowGroup = "Window";
constexpr int kMaxScreenshotAfter = 100000;

struct WindowLaunch {
    LabSetup lab;
    WindowOptions window;  // with the lab's lesson, look and shaders
};

// A word that is not an option, among the shadelab app's own, names a subcommand that does not exist.
std::string unknown_command(const CLI::App& shadelab, const std::string& word) {
    std::string commands;
    for (const CLI::App* subcommand : shadelab.get_subcommands([](const CLI::App*) { return true; }))
        commands += subcommand->get_name() + ", ";
    const std::string lesson_hint = fs::path(word).extension() == ".toml"
                                        ? "a lesson opens with --lesson " + shown(word) + "; "
                                        : "";
    return "unknown command " + in_quotes(word) + " (" + lesson_hint + "accepted: " + commands + "--help, --version)";
}

// What CLI11 fills for the window, and how it becomes a WindowLaunch.
class WindowArguments {
public:
    void add_to(CLI::App& app);
    WindowLaunch read(const CLI::App& app, std::vector<std::string>& errors) const;

private:
    void read_window(WindowOptions& window, std::vector<std::string>& errors) const;

    LabOptions lab_;
    SizeOption size_{{1440, 900}};
    bool fullscreen_ = false, presenter_notes_ = false;
    TextOption monitor_{"--monitor", "N|NAME", "a monitor's number (from 1) or name"};
    TextOption benchmark_frames_{"--benchmark-frames", "N", "a positive integer"};
    TextOption screenshot_{"--screenshot", "FILE.png", "the image file to write (FILE.png)"};
    TextOption screenshot_after_{"--screenshot-after", "N", "a whole number of frames from 1 to 100000"};
    TextOption export_dir_{"--export-dir", "DIR", "an existing folder"};
    TextOption save_state_{"--save-state", "FILE", "a file to write the state to"};
};

void WindowArguments::add_to(CLI::App& app) {
    lab_.add_to(app);
    size_.add_to(app, "window size", kWindowGroup);
    app.add_flag("--fullscreen", fullscreen_, "start fullscreen (F11 toggles)")->group(kWindowGroup);
    monitor_.add_to(app, "with --present or --fullscreen: the monitor to fill (an unknown one lists them)",
                    kWindowGroup);
    app.add_flag("--presenter-notes", presenter_notes_,
                 "the lesson's teacher notes in a second window, for your own screen (T toggles)")
        ->group(kWindowGroup);
    benchmark_frames_.add_to(app, "render N frames without vsync, print the frames per second, exit", kWindowGroup);
    screenshot_.add_to(app, "save the window's first settled frame (or frame N) and exit", kWindowGroup);
    screenshot_after_.add_to(app, "take the --screenshot after N frames (default 3: the layout has settled)",
                             kWindowGroup);
    export_dir_.add_to(app, "save F12's pictures there (default: the XDG pictures folder, ~/Pictures or ~)",
                       kWindowGroup);
    save_state_.add_to(app, "write the lab state (KEY=VALUE lines) there on exit", kWindowGroup);
}

WindowLaunch WindowArguments::read(const CLI::App& app, std::vector<std::string>& errors) const {
    for (const LeftOver& left : left_over(app)) {
        if (left.option) {
            errors.push_back(unknown_option(app, left.word));
            continue;
        }
        errors.push_back(unknown_command(app, left.word));
        break;  // the words after it were meant for that command
    }
    // The first view: a point already picked, so the five vectors and their numbers show at once.
    LabState first_view;
    first_view.pick = Pick{true, glm::normalize(glm::vec3(0.35f, 0.3f, 0.88f))};
    WindowLaunch launch;
    read_window(launch.window, errors);
    launch.lab = lab_.read(first_view, errors);
    const LabSetup& lab = launch.lab;
    launch.window.shaders = lab.shaders;
    launch.window.look = lab.look;
    launch.window.fullscreen = launch.window.fullscreen || lab.present;
    if (monitor_.given() && !launch.window.fullscreen)
        errors.push_back("--monitor needs --present or --fullscreen (it names the monitor the view fills)");
    launch.window.lesson = lab.lesson;
    launch.window.lesson_options = LessonOptions{default_progress_file(), lab.step, lab.teacher_notes};
    launch.window.assignments = lab.assignments;
    std::vector<NamedPath> outputs;
    if (!launch.window.screenshot.empty()) outputs.push_back({"--screenshot", launch.window.screenshot});
    if (!launch.window.save_state.empty()) outputs.push_back({"--save-state", launch.window.save_state});
    check_output_paths(outputs, lab.inputs, errors);
    return launch;
}

void WindowArguments::read_window(WindowOptions& window, std::vector<std::string>& errors) const {
    window.size = size_.read(errors);
    window.fullscreen = fullscreen_;
    window.presenter_notes = presenter_notes_;
    if (const auto monitor = monitor_.value(errors)) window.monitor = *monitor;
    if (const auto text = benchmark_frames_.value(errors)) {
        const auto frames = parse_int(*text);
        if (frames && *frames >= 1) window.benchmark_frames = *frames;
        else errors.push_back(benchmark_frames_.not_accepted(*text));
    }
    if (const auto screenshot = screenshot_.value(errors)) {
        window.screenshot = *screenshot;
        if (window.screenshot.extension() != ".png")
            errors.push_back("--screenshot " + in_quotes(*screenshot) + " must end in .png");
    }
    if (const auto after = screenshot_after_.value(errors)) {
        const auto frames = parse_int(*after);
        if (frames && *frames >= 1 && *frames <= kMaxScreenshotAfter) window.screenshot_after = *frames;
        else errors.push_back(screenshot_after_.not_accepted(*after));
        if (!screenshot_.given()) errors.push_back("--screenshot-after needs --screenshot FILE.png");
    }
    window.export_dir = default_pictures_folder();
    if (const auto folder = export_dir_.value(errors)) {
        std::error_code error;
        if (fs::is_directory(*folder, error)) window.export_dir = *folder;
        else errors.push_back("--export-dir " + in_quotes(*folder) + " is not accepted: it is not an existing folder");
    }
    if (const auto save_state = save_state_.value(errors)) window.save_state = *save_state;
}

// Without a display, the state the window would open with is rendered headless, with the panels,
// and its path printed.
int render_instead_of_window(const WindowLaunch& launch) {
    std::cout << "shadelab: no display (DISPLAY is not set): rendering what the window would show, headless\n";
    const char* cache = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    const fs::path folder = cache && *cache ? fs::path(cache) / "shadelab"
                            : home && *home ? fs::path(home) / ".cache" / "shadelab"
                                            : fs::temp_directory_path() / "shadelab";
    std::error_code error;
    fs::create_directories(folder, error);
    RenderOptions options;
    options.lab = launch.lab;
    options.ui = true;
    options.size = launch.window.size;
    options.out = folder / "window.png";
    const int status = render_to_files(options);
    if (status == kExitOk) std::cout << options.out.string() << "\n";
    return status;
}

int open_window(const WindowLaunch& launch) {
    if (!display_available()) return render_instead_of_window(launch);
    return run_window(launch.lab.state, launch.window);
}

}  // namespace

std::function<int()> add_window_options(CLI::App& shadelab) {
    auto arguments = std::make_shared<WindowArguments>();
    arguments->add_to(shadelab);
    return [&shadelab, arguments] {
        std::vector<std::string> errors;
        const WindowLaunch launch = arguments->read(shadelab, errors);
        if (!errors.empty()) return report_bad_input(std::string(kProgramName) + ": ", errors);
        return open_window(launch);
    };
}

}  // namespace shadelab
