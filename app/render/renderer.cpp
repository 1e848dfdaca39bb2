#include "render/renderer.h"

#include "core/lighting.h"
#include "core/transforms.h"

#include <algorithm>

namespace shadelab {

Renderer::Renderer(const std::filesystem::path& shader_directory)
    : surface_(shader_directory, "surface.vert", "surface.frag") {}

void Renderer::set_mesh(const Mesh& mesh) { mesh_ = std::make_unique<GpuMesh>(mesh); }

void Renderer::set_lighting_uniforms(const LabState& state, const LightingFrame& frame) {
    const LightingInputs in = lighting_inputs(state);
    surface_.set("u_lighting_model", int(in.model));
    surface_.set("u_exponent", in.exponent);
    surface_.set("u_normalize_halfway", in.normalize_halfway);
    surface_.set("u_material_color", in.material_color);
    surface_.set("u_light_color", in.light_color);
    surface_.set("u_ka", in.ka);
    surface_.set("u_kd", in.kd);
    surface_.set("u_ks", in.ks);

    surface_.set("u_point_to_space", frame.point_to_space);
    surface_.set("u_divide_by_w", frame.divide_by_w);
    surface_.set("u_normal_to_space", frame.normal_to_space);
    surface_.set("u_local_viewer", frame.local_viewer);
    surface_.set("u_eye", frame.eye);
    surface_.set("u_view_dir", frame.view_dir);
    surface_.set("u_light", frame.light);
}

void Renderer::draw_surface(const LabState& state, glm::ivec2 size) {
    glViewport(0, 0, size.x, size.y);
    glClearColor(state.background.x, state.background.y, state.background.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!mesh_) return;

    const float aspect = float(size.x) / float(size.y);
    const glm::mat4 model_view_projection =
        projection_matrix(state.camera, aspect) * view_matrix(state.camera) * model_matrix(state);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    surface_.use();
    surface_.set("u_model_view_projection", model_view_projection);
    surface_.set("u_shading", int(state.shading));
    set_lighting_uniforms(state, make_lighting_frame(state, aspect));
    mesh_->draw();
}

Image Renderer::read_pixels(glm::ivec2 size) {
    Image image(size.x, size.y);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> bottom_up(image.rgba.size());
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    const std::size_t row = std::size_t(size.x) * 4;
    for (int y = 0; y < size.y; ++y)   // GL rows run bottom-up
        std::copy_n(&bottom_up[std::size_t(size.y - 1 - y) * row], row, image.at(0, y));
    return image;
}

}  // namespace shadelab
