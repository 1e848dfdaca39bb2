#include "cli/record_command.h"

#include "cli/exit_codes.h"
#include "cli/lab_options.h"
#include "core/animation.h"
#include "core/atomic_file.h"
#include "core/gif_file.h"
#include "core/mesh_loading.h"
#include "core/message_text.h"
#include "core/output_files.h"
#include "core/params.h"
#include "platform/headless_lab.h"
#include "render/shader_program.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <unistd.h>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

const std::string kAnimationGroup = "Animation";
constexpr int kDefaultFrames = 30;
constexpr float kDefaultFps = 15.0f;

struct RecordOptions {
    LabSetup lab;
    glm::ivec2 size{640, 480};
    bool ui = false;
    Animation animation;
    int frames = kDefaultFrames;
    float fps = kDefaultFps;
    fs::path out;
};

std::string range_text(float min, float max) { return format_float(min) + " to " + format_float(max); }

class RecordArguments {
public:
    void add_to(CLI::App& app);
    RecordOptions read(const CLI::App& app, std::vector<std::string>& errors) const;

private:
    void read_animation(RecordOptions& o, std::vector<std::string>& errors) const;
    void read_out(RecordOptions& o, std::vector<std::string>& errors) const;

    LabOptions lab_;
    SizeOption size_{{640, 480}, kMaxAnimationSize};
    bool ui_ = false, log_ = false;
    TextOption orbit_{"--orbit", "SECONDS", "the seconds of one turn, a number"};
    TextOption sweep_{"--sweep", "KEY=FROM..TO", "KEY=FROM..TO, e.g. blinn_exponent=1..256"};
    TextOption toggle_{"--toggle", "KEY=A,B", "KEY=A,B, e.g. lighting=phong,blinn-phong"};
    TextOption frames_{"--frames", "N",
                       "a whole number of frames from " + std::to_string(kMinAnimationFrames) + " to " +
                           std::to_string(kMaxAnimationFrames)};
    TextOption fps_{"--fps", "F", "frames per second, a number from " + range_text(kMinAnimationFps, kMaxAnimationFps)};
    TextOption out_{"--out", "FILE.gif", "the animation file to write (FILE.gif)"};
};

void RecordArguments::add_to(CLI::App& app) {
    lab_.add_to(app);
    size_.add_to(app, "frame size", kAnimationGroup);
    app.add_flag("--ui", ui_, "also draw the panels, as the window shows them")->group(kAnimationGroup);
    orbit_.add_to(app, "turn the camera once round its target in SECONDS (frames: SECONDS x --fps)", kAnimationGroup);
    sweep_.add_to(app, "move a numeric parameter from FROM to TO", kAnimationGroup);
    app.add_flag("--log", log_, "sweep in even steps of the logarithm (both ends above 0)")->group(kAnimationGroup);
    toggle_.add_to(app, "show KEY=A for the first half of the frames, KEY=B for the second", kAnimationGroup);
    frames_.add_to(app, "how many frames for --sweep and --toggle (default 30)", kAnimationGroup);
    fps_.add_to(app, "frames per second (default 15)", kAnimationGroup);
    out_.add_to(app, "where to write the animation (needed; .gif; .mp4 is not available yet)", kAnimationGroup);
}

RecordOptions RecordArguments::read(const CLI::App& app, std::vector<std::string>& errors) const {
    report_left_over(app, "record takes options only (see shadelab record --help)", errors);
    RecordOptions o;
    o.size = size_.read(errors);
    o.lab = lab_.read(LabState{}, errors);
    o.ui = ui_;
    if (const auto text = fps_.value(errors)) {
        const auto fps = parse_float(*text);
        if (fps && *fps >= kMinAnimationFps && *fps <= kMaxAnimationFps) o.fps = *fps;
        else errors.push_back(fps_.not_accepted(*text));
    }
    read_animation(o, errors);
    read_out(o, errors);
    return o;
}

void RecordArguments::read_animation(RecordOptions& o, std::vector<std::string>& errors) const {
    const int chosen = int(orbit_.given()) + int(sweep_.given()) + int(toggle_.given());
    if (chosen != 1) {
        errors.push_back(chosen == 0 ? "record needs what to animate: --orbit SECONDS, --sweep KEY=FROM..TO or "
                                       "--toggle KEY=A,B"
                                     : "--orbit, --sweep and --toggle exclude each other: give one");
        return;
    }
    if (log_ && !sweep_.given()) errors.push_back("--log goes with --sweep only");
    std::string error;
    if (const auto text = orbit_.value(errors)) {
        const auto seconds = parse_float(*text);
        const int frames = seconds ? int(std::lround(*seconds * o.fps)) : 0;
        if (!seconds || frames < kMinAnimationFrames || frames > kMaxAnimationFrames)
            errors.push_back("--orbit " + in_quotes(*text) + " is not accepted: expected seconds that make " +
                             std::to_string(kMinAnimationFrames) + " to " + std::to_string(kMaxAnimationFrames) +
                             " frames at " + format_float(o.fps) + " fps (SECONDS x --fps)");
        o.animation.kind = AnimationKind::Orbit;
        o.frames = frames;
        if (frames_.given()) errors.push_back("--frames does not go with --orbit: its frames are SECONDS x --fps");
        return;
    }
    if (const auto text = sweep_.value(errors)) {
        if (const auto sweep = parse_sweep(*text, log_, error)) o.animation = *sweep;
        else errors.push_back("--sweep " + in_quotes(*text) + ": " + error);
    }
    if (const auto text = toggle_.value(errors)) {
        if (const auto toggle = parse_toggle(*text, error)) o.animation = *toggle;
        else errors.push_back("--toggle " + in_quotes(*text) + ": " + error);
    }
    if (const auto text = frames_.value(errors)) {
        const auto frames = parse_int(*text);
        if (frames && *frames >= kMinAnimationFrames && *frames <= kMaxAnimationFrames) o.frames = *frames;
        else errors.push_back(frames_.not_accepted(*text));
    }
}

void RecordArguments::read_out(RecordOptions& o, std::vector<std::string>& errors) const {
    const auto out = out_.value(errors);
    if (!out_.given()) errors.push_back("record needs --out FILE.gif");
    if (!out) return;
    o.out = *out;
    const fs::path extension = o.out.extension();
    if (extension == ".mp4")
        errors.push_back("--out " + in_quotes(*out) +
                         ": MP4 is not available in this version of shadelab; record writes .gif (giflib)");
    else if (extension != ".gif") errors.push_back("--out " + in_quotes(*out) + " must end in .gif");
    const fs::path folder = o.out.has_parent_path() ? o.out.parent_path() : fs::path(".");
    std::error_code error;
    if (!fs::is_directory(folder, error))  // found before recording, not after
        errors.push_back("--out " + in_quotes(*out) + ": the folder " + in_quotes(folder.string()) + " does not exist");
    if (const auto unwritable = unwritable_name(o.out)) errors.push_back("--out: " + *unwritable);
    check_output_paths({{"--out", o.out}}, o.lab.inputs, errors);
}

// "recording [##########..........] 15/30" on one line, redrawn, when stderr is a terminal.
class ProgressBar {
public:
    explicit ProgressBar(int total) : total_(total), shown_(isatty(STDERR_FILENO) == 1) {}
    void update(int done) const {
        if (!shown_) return;
        constexpr int kWidth = 30;
        const int filled = done * kWidth / total_;
        std::cerr << "\rrecording [" << std::string(std::size_t(filled), '#')
                  << std::string(std::size_t(kWidth - filled), '.') << "] " << done << "/" << total_
                  << (done == total_ ? "\n" : "") << std::flush;
    }

private:
    int total_;
    bool shown_;
};

int record(const RecordOptions& o) {
    // Every frame's state is checked before anything is drawn.
    if (const auto errors = invalid_frames(o.lab.state, o.animation, o.frames); !errors.empty())
        return report_bad_input("shadelab record: ", errors);
    const ObjLoadResult mesh = load_state_mesh(o.lab.state);
    if (!mesh.mesh) {
        for (const auto& e : mesh.errors) std::cerr << "shadelab record: " << escape_controls(e) << "\n";
        return kExitBadInput;
    }
    std::string error;
    const auto lab = HeadlessLab::create(o.size, find_shader_directory(o.lab.shaders), error, o.lab.look);
    if (!lab) {
        std::cerr << "shadelab record: " << escape_controls(error) << "\n";
        return kExitFailure;
    }
    lab->view().ui.show_panel = o.ui;
    lab->view().use_mesh(o.lab.state, *mesh.mesh);
    LabState opened = o.lab.state;
    if (o.lab.lesson)
        lab->open_lesson(*o.lab.lesson, LessonOptions{std::nullopt, o.lab.step.value_or(0), o.lab.teacher_notes},
                         opened);
    GifEncoder gif(o.size, gif_delay_centiseconds(o.fps));
    const ProgressBar progress(o.frames);
    for (int i = 0; i < o.frames; ++i) {
        LabState state = animation_frame(o.lab.state, o.animation, i, o.frames);
        // The panels' auto-sized parts settle over frames; the 3D view alone needs one.
        const bool settle = i == 0 || o.ui;
        if (const auto failed = gif.add_frame(settle ? lab->settled_frame(state) : lab->frame(state))) {
            std::cerr << "shadelab record: " << *failed << "\n";
            return kExitFailure;
        }
        progress.update(i + 1);
    }
    const auto bytes = gif.finish(error);
    if (!bytes) {
        std::cerr << "shadelab record: " << error << "\n";
        return kExitFailure;
    }
    OutputFiles outputs;
    if (const auto failed = outputs.write(o.out, *bytes)) {
        std::cerr << "shadelab record: " << escape_controls(*failed) << "\n";
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace

Subcommand add_record_command(CLI::App& shadelab) {
    return add_subcommand<RecordArguments>(
        shadelab, "record", "record an animation (an orbit, a sweep, a toggle) as a GIF, headless", record);
}

}  // namespace shadelab
