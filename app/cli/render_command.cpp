#include "cli/render_command.h"

#include "cli/exit_codes.h"
#include "cli/report_json.h"
#include "core/atomic_file.h"
#include "core/mesh_loading.h"
#include "core/params.h"
#include "core/picking.h"
#include "core/png_io.h"
#include "core/read_file.h"
#include "lessons/lesson_parser.h"
#include "platform/headless_context.h"
#include "platform/headless_lab.h"
#include "render/renderer.h"

#include <algorithm>
#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

std::optional<glm::ivec2> parse_size(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    const auto w = parse_int(text.substr(0, x)), h = parse_int(text.substr(x + 1));
    if (!w || !h) return std::nullopt;
    const glm::ivec2 size{*w, *h};
    if (size.x < 1 || size.y < 1 || size.x > kMaxImageSide || size.y > kMaxImageSide) return std::nullopt;
    return size;
}

static std::optional<glm::ivec2> parse_pixel(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) return std::nullopt;
    const auto x = parse_int(text.substr(0, comma)), y = parse_int(text.substr(comma + 1));
    if (!x || !y) return std::nullopt;
    return glm::ivec2{*x, *y};
}

// A lesson with step (from 1) checked against its steps; nullopt after saying what is wrong.
static std::optional<Lesson> load_lesson_at(const fs::path& path, int step, const std::string& option,
                                            std::vector<std::string>& errors) {
    LessonLoadResult lesson = load_lesson(path);
    for (const auto& e : lesson.errors) errors.push_back(option + " " + e);
    if (!lesson.lesson) return std::nullopt;
    const int steps = int(lesson.lesson->steps.size());
    if (step < 1 || step > steps) {
        errors.push_back("--step " + std::to_string(step) + " is not accepted: " + path.string() + " has steps 1 to " +
                         std::to_string(steps));
        return std::nullopt;
    }
    return std::move(lesson.lesson);
}

// A lesson (.toml) gives the state of one of its steps; any other file is KEY=VALUE lines.
static void apply_state_file(LabState& state, const fs::path& path, int step, std::vector<std::string>& errors) {
    if (path.extension() == ".toml") {
        if (const auto lesson = load_lesson_at(path, step, "--state", errors))
            state = apply_step(state, *lesson, std::size_t(step - 1));
        return;
    }
    std::string error;
    const auto text = read_whole_file(path, "a state file", error);
    if (!text) {
        errors.push_back("--state " + error);
        return;
    }
    for (auto& e : apply_state_text(state, *text, path.string())) errors.push_back(std::move(e));
}

RenderOptions parse_render_options(const std::vector<std::string>& args, std::vector<std::string>& errors,
                                   const LabState& base) {
    RenderOptions o;
    o.state = base;
    std::vector<std::string> assignments;
    std::vector<fs::path> state_files;
    std::optional<std::string> pick_text;
    std::optional<fs::path> lesson_file;
    std::optional<float> ui_scale;
    int step = 1;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const auto value = [&]() -> std::optional<std::string> {
            if (i + 1 < args.size()) return args[++i];
            errors.push_back(arg + " needs a value");
            return std::nullopt;
        };
        if (arg == "--plain") {
            o.plain = true;
        } else if (arg == "--ui") {
            o.ui = true;
        } else if (arg == "--set") {
            if (auto v = value()) assignments.push_back(*v);
        } else if (arg == "--state") {
            if (auto v = value()) state_files.emplace_back(*v);
        } else if (arg == "--step") {
            if (auto v = value()) {
                if (auto n = parse_int(*v)) step = *n;
                else errors.push_back("--step '" + *v + "' is not accepted: expected a step number (1 is the first)");
                o.step = std::size_t(std::max(step - 1, 0));
            }
        } else if (arg == "--lesson") {
            if (auto v = value()) lesson_file = *v;
        } else if (arg == "--present") {
            o.present = true;
        } else if (arg == "--high-contrast") {
            o.look.theme = Theme::HighContrast;
        } else if (arg == "--teacher-notes") {
            o.teacher_notes = true;
        } else if (arg == "--ui-scale") {
            if (auto v = value()) {
                ui_scale = parse_float(*v);
                if (!ui_scale || *ui_scale < kMinUiScale || *ui_scale > kMaxUiScale)
                    errors.push_back("--ui-scale '" + *v + "' is not accepted: expected a number from " +
                                     format_float(kMinUiScale) + " to " + format_float(kMaxUiScale));
            }
        } else if (arg == "--size") {
            if (auto v = value()) {
                if (auto size = parse_size(*v)) o.size = *size;
                else errors.push_back("--size '" + *v + "' is not accepted: expected WxH, each side from 1 to " +
                                      std::to_string(kMaxImageSide) + " (for example 800x600)");
            }
        } else if (arg == "--pick") {
            pick_text = value();
        } else if (arg == "--report") {
            if (auto v = value()) o.report = *v;
        } else if (arg == "--out") {
            if (auto v = value()) o.out = *v;
        } else if (arg == "--shaders") {
            if (auto v = value()) o.shaders = *v;
        } else {
            errors.push_back("unknown option '" + arg + "' for render (see shadelab --help)");
        }
    }
    if (o.present) o.look = Look{kPresenterUiScale, Theme::HighContrast};
    if (ui_scale) o.look.ui_scale = *ui_scale;
    // A lesson, then state files, then --set in order, so the command line has the last word.
    if (lesson_file) {
        o.lesson = load_lesson_at(*lesson_file, step, "--lesson", errors);
        if (o.lesson) o.state = apply_step(LabState{}, *o.lesson, std::size_t(step - 1));   // the step alone
    }
    for (const auto& file : state_files) apply_state_file(o.state, file, step, errors);
    o.assignments = assignments;
    const bool lesson_state = std::any_of(state_files.begin(), state_files.end(),
                                          [](const fs::path& f) { return f.extension() == ".toml"; });
    if (o.step && !lesson_file && !lesson_state)
        errors.push_back("--step needs a lesson: --lesson FILE.toml or --state FILE.toml");
    for (const auto& assignment : assignments)
        if (auto error = apply_assignment(o.state, assignment)) errors.push_back("--set " + *error);
    for (auto& e : validate(o.state)) errors.push_back(std::move(e));

    if (pick_text) {
        const auto pixel = parse_pixel(*pick_text);
        if (!pixel || pixel->x < 0 || pixel->y < 0 || pixel->x >= o.size.x || pixel->y >= o.size.y)
            errors.push_back("--pick '" + *pick_text + "' is not accepted: expected X,Y with 0 <= X < " +
                             std::to_string(o.size.x) + " and 0 <= Y < " + std::to_string(o.size.y) +
                             " (column, row from the top-left)");
        else o.pick = pixel;
    }
    if (!o.report.empty() && !pick_text) errors.push_back("--report needs --pick X,Y (the pixel to report on)");
    if (o.plain && o.ui) errors.push_back("--plain and --ui exclude each other (--plain draws only the lit surface)");
    if (o.out.empty()) errors.push_back("render needs --out FILE.png");
    else if (o.out.extension() != ".png") errors.push_back("--out '" + o.out.string() + "' must end in .png");
    return o;
}

namespace {

struct Rendered {
    Image image;
    Readout readout;                      // at the pick, if there is one
    std::optional<glm::vec3> pixel_color; // the lit surface's pixel there, before any overlay
};

// Whether anything is drawn over the surface: a pick's gizmos, hedgehogs, the heatmap's colour
// bar, the lobe plot or the panel need the lab's ImGui frame; the rest the renderer alone draws.
bool needs_lab_frame(const RenderOptions& o) {
    const Overlays& show = o.state.show;
    return !o.plain && (o.ui || o.pick || show.normals || show.view_vectors || show.heatmap || show.split || show.lobe_plot ||
                          show.observer);
}

// The lit surface only: the renderer alone, the readout over the whole image. Without overlays
// the lab frame draws these same pixels; this path just starts faster.
Rendered render_surface(const RenderOptions& o, const Mesh& mesh, std::string& error) {
    auto context = HeadlessContext::create(o.size, error);
    if (!context) return {};
    Renderer renderer(find_shader_directory(o.shaders));
    renderer.set_mesh(mesh);
    renderer.draw_lit_frame(o.state, o.size);
    Rendered r{Renderer::read_pixels(o.size), {}, {}};
    if (o.pick) {
        r.readout = make_readout(o.state, mesh, o.size, *o.pick);
        if (r.readout.hit) r.pixel_color = r.image.color(o.pick->x, o.pick->y);
    }
    return r;
}

// The lab's own frame, as the window draws it (with the panel if --ui).
Rendered render_lab(const RenderOptions& o, const Mesh& mesh, std::string& error) {
    auto lab = HeadlessLab::create(o.size, find_shader_directory(o.shaders), error, o.look);
    if (!lab) return {};
    lab->view().ui.show_panel = o.ui;
    lab->view().use_mesh(o.state, mesh);
    LabState state = o.state;
    if (o.lesson) {   // the lesson pane, at the step whose state o.state already holds
        lab->open_lesson(*o.lesson, LessonOptions{std::nullopt, o.step.value_or(0), o.teacher_notes}, state);
        state = o.state;
    }
    lab->frame(state);   // lays out the view, so the pick knows where the 3D view is
    const bool hit = o.pick && lab->view().pick_pixel(state, glm::vec2(*o.pick));
    // The panel's auto-sized parts need ImGui's layout to settle; the 3D view alone does not.
    Rendered r{o.ui ? lab->settled_frame(state) : lab->frame(state), {}, {}};
    if (o.pick) {
        r.readout = lab->view().info().readout;
        r.readout.hit = hit && r.readout.hit;
        r.readout.pixel = *o.pick;
        if (r.readout.hit) r.pixel_color = lab->view().info().gpu_color;
    }
    return r;
}

}  // namespace

int render_to_files(const RenderOptions& o) {
    const ObjLoadResult mesh = load_state_mesh(o.state);
    if (!mesh.mesh) {
        for (const auto& e : mesh.errors) std::cerr << "shadelab: " << e << "\n";
        return kExitBadInput;
    }
    const LightingFrame frame = make_lighting_frame(o.state, float(o.size.x) / float(o.size.y));
    for (const auto& w : frame.warnings) std::cerr << "shadelab: warning: " << w << "\n";

    std::string error;
    Rendered rendered;
    try {
        rendered = needs_lab_frame(o) ? render_lab(o, *mesh.mesh, error) : render_surface(o, *mesh.mesh, error);
    } catch (const ShaderError& e) {
        std::cerr << "shadelab: " << e.what() << "\n";
        return kExitFailure;
    }
    if (!error.empty()) {
        std::cerr << "shadelab: " << error << "\n";
        return kExitFailure;
    }
    // The PNG first; if the report then fails, the PNG goes too: a failed command leaves nothing.
    if (auto e = write_png(o.out, rendered.image)) {
        std::cerr << "shadelab: " << *e << "\n";
        return kExitBadInput;
    }
    if (o.pick && !o.report.empty()) {
        if (auto e = write_file_atomically(o.report, report_json(o.state, rendered.readout, rendered.pixel_color, frame.warnings))) {
            std::error_code ignored;
            fs::remove(o.out, ignored);
            std::cerr << "shadelab: " << *e << "\n";
            return kExitBadInput;
        }
    }
    return kExitOk;
}

int run_render_command(const std::vector<std::string>& args) {
    std::vector<std::string> errors;
    const RenderOptions options = parse_render_options(args, errors);
    if (!errors.empty()) {
        for (const auto& e : errors) std::cerr << "shadelab render: " << e << "\n";
        return kExitBadInput;
    }
    return render_to_files(options);
}

}  // namespace shadelab
