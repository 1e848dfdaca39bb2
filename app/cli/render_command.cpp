#include "cli/render_command.h"

#include "cli/exit_codes.h"
#include "cli/report_json.h"
#include "core/camera_control.h"
#include "core/compare.h"
#include "core/framing.h"
#include "core/mesh_loading.h"
#include "core/message_text.h"
#include "core/output_files.h"
#include "core/params.h"
#include "core/picking.h"
#include "core/png_io.h"
#include "core/transforms.h"
#include "platform/headless_context.h"
#include "platform/headless_lab.h"
#include "render/multisample_target.h"
#include "render/renderer.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

const std::string kImageGroup = "Image";

std::optional<glm::ivec2> parse_pixel(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) return std::nullopt;
    const auto x = parse_int(text.substr(0, comma)), y = parse_int(text.substr(comma + 1));
    if (!x || !y) return std::nullopt;
    return glm::ivec2{*x, *y};
}

// What CLI11 fills for `render`, and how it becomes RenderOptions.
class RenderArguments {
public:
    void add_to(CLI::App& app);
    RenderOptions read(const CLI::App& app, std::vector<std::string>& errors) const;

private:
    void read_pick(RenderOptions& o, std::vector<std::string>& errors) const;
    void read_files(RenderOptions& o, std::vector<std::string>& errors) const;

    LabOptions lab_;
    SizeOption size_{{800, 600}};
    bool plain_ = false, ui_ = false;
    TextOption pick_{"--pick", "X,Y", "X,Y, the column and row from the top-left"};
    TextOption report_{"--report", "FILE.json", "a file for the readout (FILE.json)"};
    TextOption out_{"--out", "FILE.png", "the image file to write (FILE.png)"};
};

void RenderArguments::add_to(CLI::App& app) {
    lab_.add_to(app);
    size_.add_to(app, "image size", kImageGroup);
    app.add_flag("--plain", plain_, "only the lit surface over the background, no overlays")->group(kImageGroup);
    app.add_flag("--ui", ui_, "also draw the panels and readout, exactly as the window shows them")->group(kImageGroup);
    pick_.add_to(app, "pick the pixel at column X, row Y (origin top-left)", kImageGroup);
    report_.add_to(app, "write the readout at the pick as JSON (needs --pick)", kImageGroup);
    out_.add_to(app, "where to write the image (needed)", kImageGroup);
}

RenderOptions RenderArguments::read(const CLI::App& app, std::vector<std::string>& errors) const {
    report_left_over(app, "render takes options only (see shadelab render --help)", errors);
    RenderOptions o;
    o.size = size_.read(errors);
    o.lab = lab_.read(LabState{}, errors);
    o.plain = plain_;
    o.ui = ui_;
    read_pick(o, errors);
    read_files(o, errors);
    if (o.plain && o.ui) errors.push_back("--plain and --ui exclude each other (--plain draws only the lit surface)");
    return o;
}

void RenderArguments::read_pick(RenderOptions& o, std::vector<std::string>& errors) const {
    const auto text = pick_.value(errors);
    if (!text) return;
    const auto pixel = parse_pixel(*text);
    if (!pixel || pixel->x < 0 || pixel->y < 0 || pixel->x >= o.size.x || pixel->y >= o.size.y)
        errors.push_back("--pick " + in_quotes(*text) + " is not accepted: expected X,Y with 0 <= X < " +
                         std::to_string(o.size.x) + " and 0 <= Y < " + std::to_string(o.size.y) +
                         " (column, row from the top-left)");
    else o.pick = pixel;
}

void RenderArguments::read_files(RenderOptions& o, std::vector<std::string>& errors) const {
    if (const auto report = report_.value(errors)) o.report = *report;
    if (report_.given() && !pick_.given()) errors.push_back("--report needs --pick X,Y (the pixel to report on)");
    const auto out = out_.value(errors);
    if (!out_.given()) errors.push_back("render needs --out FILE.png");
    else if (out && fs::path(*out).extension() != ".png")
        errors.push_back("--out " + in_quotes(*out) + " must end in .png");
    if (out) o.out = *out;
    std::vector<NamedPath> outputs;
    if (out) outputs.push_back({"--out", o.out});
    if (!o.report.empty()) outputs.push_back({"--report", o.report});
    check_output_paths(outputs, o.lab.inputs, errors);
}

}  // namespace

Subcommand add_render_command(CLI::App& shadelab) {
    return add_subcommand<RenderArguments>(shadelab, "render", "draw one state to a PNG, headless (no display needed)",
                                           render_to_files);
}

RenderOptions parse_render_options(const std::vector<std::string>& args, std::vector<std::string>& errors) {
    CLI::App app{"", "render"};
    app.allow_extras();
    RenderArguments arguments;
    arguments.add_to(app);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        errors.push_back(e.what());
        return {};
    }
    return arguments.read(app, errors);
}

namespace {

struct Rendered {
    Image image;
    Readout readout;                       // at the pick, if there is one
    std::optional<glm::vec3> pixel_color;  // the lit surface's pixel there, before any overlay
};

// Whether anything is drawn over the surface: a pick's gizmos, hedgehogs, the heatmap's colour
// bar, the lobe plot or the panel need the lab's ImGui frame; the rest the renderer alone draws.
bool needs_lab_frame(const RenderOptions& o) {
    const Overlays& show = o.lab.state.show;
    const bool picked = o.pick || (o.lab.state.pick.active && show.gizmos);
    return !o.plain && (o.ui || picked || show.normals || show.view_vectors || show.heatmap ||
                        o.lab.state.compare.what != Compare::Off || show.lobe_plot || show.observer);
}

// The lit surface only: the renderer alone, the readout over the whole image. Without overlays
// the lab frame draws these same pixels (framed and antialiased the same way); this path just
// starts faster.
Rendered render_surface(const RenderOptions& o, const Mesh& mesh, std::string& error) {
    auto context = HeadlessContext::create(o.size, error);
    if (!context) return {};
    Renderer renderer(find_shader_directory(o.lab.shaders));
    renderer.set_mesh(mesh);
    const LabState& state = o.lab.state;
    const Look& look = o.lab.look;
    const Camera camera = viewing_camera(state, float(o.size.x) / float(o.size.y));
    const float view_scale = look.ui_scale.value_or(output_ui_scale(o.size));
    const Camera viewer = with_lens(camera,
                                    fitting_lens(camera, o.size, object_points(mesh, model_matrix(state), view_scale)));
    MultisampleTarget target;
    target.begin(o.size, look.antialiasing ? kAntialiasingSamples : 1);
    renderer.draw_lit_frame(state, o.size, viewer, view_background(state, theme_palette(look.theme)));
    target.resolve_all();
    Rendered r{Renderer::read_pixels(o.size), {}, {}};
    if (o.pick) {
        if (const auto hit = pick(mesh, model_matrix(state), pixel_ray(viewer, o.size, glm::vec2(*o.pick)))) {
            const float x = float(o.pick->x) + 0.5f;  // the band is the number of band edges left of it
            const std::vector<float> edges = compare_band_edges_x(state, Viewport{{0, 0}, o.size}, viewer);
            const auto band = std::count_if(edges.begin(), edges.end(), [x](float edge) { return edge <= x; });
            r.readout = make_readout(band_state(state, int(band)), mesh, o.size, *hit);
            r.pixel_color = r.image.color(o.pick->x, o.pick->y);
        }
        r.readout.pixel = *o.pick;
    }
    return r;
}

// The lab's own frame, as the window draws it (with the panel if --ui).
Rendered render_lab(const RenderOptions& o, const Mesh& mesh, std::string& error) {
    auto lab = HeadlessLab::create(o.size, find_shader_directory(o.lab.shaders), error, o.lab.look);
    if (!lab) return {};
    lab->view().ui.show_panel = o.ui;
    lab->view().use_mesh(o.lab.state, mesh);
    LabState state = o.lab.state;
    if (o.lab.lesson) {  // the lesson pane, at the step whose state o.lab.state already holds
        lab->open_lesson(*o.lab.lesson, LessonOptions{std::nullopt, o.lab.step.value_or(0), o.lab.teacher_notes},
                         state);
        state = o.lab.state;
    }
    lab->frame(state);  // lays out the view, so the pick knows where the 3D view is
    const bool hit = o.pick && lab->view().pick_pixel(state, glm::vec2(*o.pick));
    // The panel's auto-sized parts need ImGui's layout to settle; the 3D view alone does not.
    Rendered r{o.ui ? lab->settled_frame(state) : lab->frame(state), {}, {}};
    if (o.pick) {
        r.readout = lab->view().info().readout;
        r.readout.hit = hit && r.readout.hit;
        r.readout.pixel = *o.pick;
        if (r.readout.hit) r.pixel_color = lab->view().info().readout.gpu_pixel;
    }
    return r;
}

}  // namespace

int render_to_files(const RenderOptions& o) {
    const ObjLoadResult mesh = load_state_mesh(o.lab.state);
    if (!mesh.mesh) {
        for (const auto& e : mesh.errors) std::cerr << "shadelab: " << escape_controls(e) << "\n";
        return kExitBadInput;
    }
    const LightingFrame frame = make_lighting_frame(o.lab.state, float(o.size.x) / float(o.size.y));
    for (const auto& w : frame.warnings) std::cerr << "shadelab: warning: " << w << "\n";

    std::string error;
    Rendered rendered;
    try {
        rendered = needs_lab_frame(o) ? render_lab(o, *mesh.mesh, error) : render_surface(o, *mesh.mesh, error);
    } catch (const ShaderError& e) {
        std::cerr << "shadelab: " << escape_controls(e.what()) << "\n";
        return kExitFailure;
    }
    if (!error.empty()) {
        std::cerr << "shadelab: " << error << "\n";
        return kExitFailure;
    }
    // The PNG first; if the report then fails, the PNG goes too: a failed command leaves nothing.
    OutputFiles outputs;
    std::optional<std::string> failed = outputs.write_png(o.out, rendered.image);
    if (!failed && o.pick && !o.report.empty())
        failed = outputs.write(o.report,
                               report_json(o.lab.state, rendered.readout, rendered.pixel_color, frame.warnings));
    if (failed) {
        outputs.remove_all();
        std::cerr << "shadelab: " << escape_controls(*failed) << "\n";
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace shadelab
