#include "render/renderer.h"

#include "core/colormap.h"
#include "core/compare.h"
#include "core/culling.h"
#include "core/lighting.h"
#include "core/transforms.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

float compare_divider_x(const LabState& state, Viewport viewport, const Camera& viewer) {
    return float(viewport.origin.x) + drawn_divider(state, viewer, viewport.aspect()) * float(viewport.size.x);
}

std::vector<float> compare_band_edges_x(const LabState& state, Viewport viewport, const Camera& viewer) {
    std::vector<float> edges = drawn_band_edges(state, viewer, viewport.aspect());
    for (float& edge : edges) edge = float(viewport.origin.x) + edge * float(viewport.size.x);
    return edges;
}

SurfaceVariant surface_variant(const LabState& state, const LightingFrame& frame, bool heatmap,
                               const NormalMapping& mapping) {
    SurfaceVariant variant;
    variant.shading = state.shading;
    variant.heatmap = heatmap;
    // The heatmap lights nothing: one light and no map. Its switches follow the state all the same,
    // so that the code pane's taken branches (core/code_tags.h) are always the program's.
    variant.lights = heatmap ? 1 : int(frame.lights.size());
    variant.normal_map = !heatmap && mapping.map != nullptr;
    variant.tangent_space = !heatmap && mapping.tangent_space;
    const LightingInputs in = lighting_inputs(state);
    variant.lighting = in.model;
    variant.normalize_halfway = in.normalize_halfway;
    variant.divide_by_w = frame.divide_by_w;
    variant.local_viewer = frame.local_viewer;
    variant.renormalize = !state.mistake.no_renormalize;
    variant.map_without_tbn = variant.normal_map && mapping.without_tbn;
    return variant;
}

std::string surface_defines(const SurfaceVariant& variant) {
    const auto define = [](const char* name, const std::string& value) {
        return "#define " + std::string(name) + " " + value + "\n";
    };
    const auto boolean = [](bool on) { return std::string(on ? "true" : "false"); };
    return define("SHADING", std::to_string(int(variant.shading))) + define("LIGHTS", std::to_string(variant.lights)) +
           (variant.heatmap ? define("HEATMAP", "1") : "") + (variant.normal_map ? define("NORMAL_MAP", "1") : "") +
           (variant.tangent_space ? define("TANGENT_SPACE", "1") : "") +
           define("LIGHTING", std::to_string(int(variant.lighting))) +
           define("NORMALIZE_HALFWAY", boolean(variant.normalize_halfway)) +
           define("DIVIDE_BY_W", boolean(variant.divide_by_w)) + define("LOCAL_VIEWER", boolean(variant.local_viewer)) +
           define("RENORMALIZE", boolean(variant.renormalize)) +
           define("MAP_WITHOUT_TBN", boolean(variant.map_without_tbn));
}

Renderer::Renderer(const std::filesystem::path& shader_directory) : shader_directory_(shader_directory) {
    surface_program({});  // report shader errors now, not at the first frame
}

ShaderProgram& Renderer::surface_program(const SurfaceVariant& variant) {
    auto& program = programs_[variant];
    if (!program)
        program = std::make_unique<ShaderProgram>(shader_directory_, kSurfaceVertex, kSurfaceFragment,
                                                  surface_defines(variant));
    return *program;
}

void Renderer::set_mesh(const Mesh& mesh) {
    mesh_ = std::make_unique<GpuMesh>(mesh);
    mesh_has_tangent_frame_ = mesh.has_tangent_frame();
    closed_mesh_radius_ = is_closed_outward(mesh) ? std::optional(mesh.bounding_radius()) : std::nullopt;
}

static void set_lighting_uniforms(ShaderProgram& surface, const LabState& state, const LightingFrame& frame) {
    const LightingInputs in = lighting_inputs(state);
    surface.set("u_exponent", in.exponent);
    surface.set("u_material_color", in.material_color);
    surface.set("u_ka", in.ka);
    surface.set("u_kd", in.kd);
    surface.set("u_ks", in.ks);

    surface.set("u_point_to_space", frame.point_to_space);
    surface.set("u_normal_to_space", frame.normal_to_space);
    surface.set("u_eye", frame.eye);
    surface.set("u_view_dir", frame.view_dir);
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
        const std::string index = "[" + std::to_string(i) + "]";
        surface.set(("u_light_position" + index).c_str(), frame.lights[i].position);
        surface.set(("u_light_color" + index).c_str(), frame.lights[i].color);
    }
}

void Renderer::clear(glm::vec3 background, glm::ivec2 framebuffer_size) {
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, framebuffer_size.x, framebuffer_size.y);
    glClearColor(background.x, background.y, background.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw_mesh(const LabState& state, Viewport viewport, const Camera& viewer, Coloring coloring) {
    if (!mesh_) return;
    const glm::mat4 model = model_matrix(state);
    const glm::mat4 model_view_projection = projection_matrix(viewer, viewport.aspect()) * view_matrix(viewer) * model;
    glViewport(viewport.origin.x, viewport.origin.y, viewport.size.x, viewport.size.y);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    // Culling only where no back face can show (core/culling.h): it may change a silhouette pixel
    // that a back face won in a depth tie, nothing more. A mirroring model turns the winding.
    const bool cull = closed_mesh_radius_ && back_faces_hidden(*closed_mesh_radius_, state, viewer, viewport.aspect());
    if (cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(glm::determinant(glm::mat3(model)) > 0.0f ? GL_CCW : GL_CW);
    }
    glDisable(GL_BLEND);
    const LightingFrame frame = make_lighting_frame(state, viewport.aspect());
    const bool heatmap = coloring == Coloring::Heatmap;
    const NormalMapping mapping = heatmap ? NormalMapping{} : normal_mapping(state, mesh_has_tangent_frame_);
    ShaderProgram& surface = surface_program(surface_variant(state, frame, heatmap, mapping));
    surface.use();
    if (mapping.map) {
        if (!normal_map_ || normal_map_->map() != mapping.map.get())
            normal_map_ = std::make_unique<NormalMapTexture>(mapping.map);
        normal_map_->bind(GL_TEXTURE0);
        surface.set("u_normal_map", 0);
        surface.set("u_map_strength", state.normal_map.strength);
        surface.set("u_map_tiling", state.normal_map.tiling);
    }
    surface.set("u_model_view_projection", model_view_projection);
    if (coloring == Coloring::Heatmap) {
        surface.set("u_heat_max_degrees", kHeatmapMaxDegrees);
        surface.set("u_heat_used", normal_matrix(glm::mat3(model), state.normal_transform).matrix);
        surface.set("u_heat_correct", normal_matrix(glm::mat3(model), NormalTransform::InverseTranspose).matrix);
    }
    set_lighting_uniforms(surface, state, frame);
    mesh_->draw(state.shading);
    glDisable(GL_CULL_FACE);  // as the overlays expect
    glFrontFace(GL_CCW);
}

void Renderer::draw_bands(const LabState& state, Viewport viewport, const Camera& viewer, Coloring coloring) {
    const std::vector<float> edges = compare_band_edges_x(state, viewport, viewer);
    if (edges.empty()) {
        draw_mesh(state, viewport, viewer, coloring);
        return;
    }
    // The bands share the camera and the viewport; the scissor decides who draws where.
    glEnable(GL_SCISSOR_TEST);
    int begin = viewport.origin.x;
    for (std::size_t band = 0; band <= edges.size(); ++band) {
        const int end = band < edges.size() ? int(std::lround(edges[band])) : viewport.origin.x + viewport.size.x;
        glScissor(begin, viewport.origin.y, end - begin, viewport.size.y);
        draw_mesh(band_state(state, int(band)), viewport, viewer, coloring);
        begin = end;
    }
    glDisable(GL_SCISSOR_TEST);
}

void Renderer::draw_surface(const LabState& state, Viewport viewport, const Camera& viewer) {
    draw_bands(state, viewport, viewer, state.show.heatmap ? Coloring::Heatmap : Coloring::Lit);
}

void Renderer::draw_lit_frame(const LabState& state, glm::ivec2 framebuffer_size, const Camera& viewer,
                              glm::vec3 background) {
    clear(background, framebuffer_size);
    draw_bands(state, Viewport{{0, 0}, framebuffer_size}, viewer, Coloring::Lit);
}

std::vector<std::string> Renderer::undeclared_uniforms() const {
    std::vector<const ShaderProgram*> programs;
    for (const auto& [variant, program] : programs_) programs.push_back(program.get());
    return shadelab::undeclared_uniforms(programs);
}

Image Renderer::read_pixels(glm::ivec2 size) {
    Image image(size.x, size.y);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL rows run bottom-up; flip in place (one row of scratch, not a second image).
    const std::size_t row = std::size_t(size.x) * 4;
    std::vector<std::uint8_t> scratch(row);
    for (int top = 0, bottom = size.y - 1; top < bottom; ++top, --bottom) {
        std::copy_n(image.at(0, top), row, scratch.data());
        std::copy_n(image.at(0, bottom), row, image.at(0, top));
        std::copy_n(scratch.data(), row, image.at(0, bottom));
    }
    return image;
}

glm::vec3 Renderer::read_pixel(glm::ivec2 gl_pixel) {
    std::uint8_t rgba[4] = {};
    glReadPixels(gl_pixel.x, gl_pixel.y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    return glm::vec3(rgba[0], rgba[1], rgba[2]) / 255.0f;
}

}  // namespace shadelab
