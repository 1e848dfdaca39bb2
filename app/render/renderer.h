// Draws a frame of the lab into the current framebuffer: a frame is a function of the state,
// so the same state gives the same pixels in the window and headless.
#pragma once
#include "core/image.h"
#include "core/lab_state.h"
#include "core/spaces.h"
#include "render/gpu_mesh.h"
#include "render/shader_program.h"

#include <memory>

namespace shadelab {

class Renderer {
public:
    explicit Renderer(const std::filesystem::path& shader_directory);

    void set_mesh(const Mesh& mesh);   // uploads it; drawn until the next set_mesh

    // Clears to the background and draws the lit surface, with the viewport at size.
    void draw_surface(const LabState& state, glm::ivec2 size);

    // The pixels of the current framebuffer, top row first.
    static Image read_pixels(glm::ivec2 size);

private:
    void set_lighting_uniforms(const LabState& state, const LightingFrame& frame);

    ShaderProgram surface_;
    std::unique_ptr<GpuMesh> mesh_;
};

}  // namespace shadelab
