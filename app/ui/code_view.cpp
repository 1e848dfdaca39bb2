#include "ui/code_view.h"

#include "core/code_tags.h"
#include "core/lighting.h"
#include "core/normal_matrix_code.h"
#include "core/params.h"
#include "core/transforms.h"
#include "ui/matrix_view.h"
#include "ui/text_style.h"

#include <algorithm>

namespace shadelab {

namespace {

std::string rgb(glm::vec3 c) { return "(" + fixed(c.x) + ", " + fixed(c.y) + ", " + fixed(c.z) + ")"; }

CodeLine make_line(std::string text, CodeStyle style, int number = 0, bool pointed = false,
                   std::optional<glm::mat3> matrix = std::nullopt, std::string tag = {}) {
    return CodeLine{std::move(text), style, number, pointed, matrix, std::move(tag)};
}

CodeStyle branch_style(const ListingLine& line, const LabState& state, const LightingFrame& frame) {
    if (line.file.empty()) return CodeStyle::Loader;
    const CodeTag* tag = line.tag.empty() ? nullptr : find_code_tag(line.tag);
    if (!tag || !tag->taken) return CodeStyle::Code;
    return tag->taken(state, frame) ? CodeStyle::Taken : CodeStyle::NotTaken;
}

void add_stage(std::vector<CodeLine>& out, const std::string& title, const std::vector<ListingLine>& stage,
               const LabState& state, const LightingFrame& frame, const std::vector<std::string>& highlight) {
    out.push_back(make_line(title, CodeStyle::Heading));
    std::string file;  // the file of the last line, to say where an included one starts and ends
    for (const ListingLine& line : stage) {
        if (!line.file.empty() && line.file != file && !file.empty())
            out.push_back(make_line(line.line == 1
                                        ? "// " + line.file + ", spliced in by the loader where it is included:"
                                        : "// back in " + line.file + ":",
                                    CodeStyle::Note));
        if (!line.file.empty()) file = line.file;
        const bool pointed = !line.tag.empty() && std::count(highlight.begin(), highlight.end(), line.tag) > 0;
        out.push_back(
            make_line(line.text, branch_style(line, state, frame), line.line, pointed, std::nullopt, line.tag));
    }
}

void add_lighting_terms(std::vector<CodeLine>& out, const LabState& state, const Readout& readout) {
    out.push_back(make_line("Lighting at the pick, term by term (light_share)", CodeStyle::Heading));
    if (!readout.hit) {
        out.push_back(make_line("Pick a point on the surface to see the numbers.", CodeStyle::Note));
        return;
    }
    const LightingInputs in = lighting_inputs(state);
    const bool phong = in.model == Lighting::Phong;
    for (std::size_t i = 0; i < readout.sample.lights.size(); ++i) {
        const LightingTerms& t = readout.sample.lights[i].terms;
        const std::string base = phong ? "r.v = " + fixed(t.r_dot_v) : "n.h = " + fixed(t.n_dot_h);
        out.push_back(
            make_line("light " + std::to_string(i + 1) + ": n.l = " + fixed(t.n_dot_l) + ", " + base, CodeStyle::Code));
        out.push_back(make_line("  S = max(0, " + std::string(phong ? "r.v" : "n.h") + ")^" +
                                    format_float(in.exponent) + " = " + fixed(t.specular_factor),
                                CodeStyle::Code));
        out.push_back(make_line("  ambient  ka C L             = " + rgb(t.ambient), CodeStyle::Code));
        out.push_back(make_line("  diffuse  kd max(0, n.l) C L = " + rgb(t.diffuse), CodeStyle::Code));
        out.push_back(make_line("  specular [n.l > 0] ks S L   = " + rgb(t.specular), CodeStyle::Code));
    }
    out.push_back(make_line("colour, the sum clamped       = " + rgb(readout.sample.lit_color), CodeStyle::Code));
}

void add_normal_matrix(std::vector<CodeLine>& out, const LabState& state, const LightingFrame& frame) {
    out.push_back(make_line("C++: the normal matrix (core/spaces.cpp)", CodeStyle::Heading));
    const glm::mat3 a(frame.point_to_space);
    const bool fell_back = normal_matrix(a, state.normal_transform).fell_back_to_cofactor;
    const auto line = normal_matrix_code(frame.space, state.normal_transform, fell_back);
    if (!line) {
        out.push_back(
            make_line("(no C++ line is recorded for this space in core/normal_matrix_code.cpp)", CodeStyle::Note));
        return;
    }
    out.push_back(make_line(*line, CodeStyle::Code));
    if (const auto point = point_matrix_code(frame.space))
        out.push_back(make_line("glm::mat3(" + *point + ")", CodeStyle::Code, 0, false, a));
    out.push_back(make_line("N", CodeStyle::Code, 0, false, frame.normal_to_space));
}

}  // namespace

StageListings load_stage_listings(const std::filesystem::path& shader_directory, const SurfaceVariant& variant) {
    const std::string defines = surface_defines(variant);
    return {resolve_listing(load_shader_source(shader_directory, kSurfaceVertex, defines)),
            resolve_listing(load_shader_source(shader_directory, kSurfaceFragment, defines))};
}

std::vector<CodeLine> code_lines(const LabState& state, const LightingFrame& frame, const Readout& readout,
                                 const SurfaceVariant& variant, const StageListings& stages,
                                 const std::vector<std::string>& highlight) {
    std::vector<CodeLine> out;
    add_normal_matrix(out, state, frame);
    if (!variant.heatmap) add_lighting_terms(out, state, readout);
    const std::string defines = define_summary(surface_defines(variant));
    out.push_back(make_line("GLSL: the program running now", CodeStyle::Heading));
    out.push_back(make_line(std::string(kSurfaceVertex) + " + " + kSurfaceFragment + " (" + defines +
                                ") as the driver compiles it, the #if branches not taken left out",
                            CodeStyle::Note));
    // The stage that lights first: per vertex for flat and Gouraud shading, per pixel for Phong.
    const bool per_pixel = variant.shading == Shading::Phong && !variant.heatmap;
    const std::string vertex = std::string(kSurfaceVertex) + (per_pixel ? "" : " (lights here)");
    const std::string fragment = std::string(kSurfaceFragment) + (per_pixel ? " (lights here)" : "");
    if (per_pixel) add_stage(out, fragment, stages.fragment, state, frame, highlight);
    add_stage(out, vertex, stages.vertex, state, frame, highlight);
    if (!per_pixel) add_stage(out, fragment, stages.fragment, state, frame, highlight);
    return out;
}

std::string code_text(const std::vector<CodeLine>& lines) {
    std::string text;
    for (const CodeLine& line : lines) {
        text += line.text + "\n";
        if (line.matrix)
            for (const std::string& row : matrix_rows(*line.matrix)) text += "  " + row + "\n";
    }
    return text;
}

}  // namespace shadelab
