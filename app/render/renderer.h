// Draws a frame of the lab into the current framebuffer: a frame is a function of the state,
// so the same state gives the same pixels in the window and headless.
#pragma once
#include "core/image.h"
#include "core/lab_state.h"
#include "core/spaces.h"
#include "render/gpu_mesh.h"
#include "render/shader_program.h"

#include <map>
#include <memory>

namespace shadelab {

// A rectangle of the framebuffer in GL window coordinates (origin bottom-left), in pixels.
struct Viewport {
    glm::ivec2 origin{0};
    glm::ivec2 size{1};
    float aspect() const { return float(size.x) / float(size.y); }
};

class Renderer {
public:
    explicit Renderer(const std::filesystem::path& shader_directory);

    void set_mesh(const Mesh& mesh);   // uploads it; drawn until the next set_mesh

    // Clears the whole framebuffer to the state's background.
    static void clear(const LabState& state, glm::ivec2 framebuffer_size);

    // The lit surface only: what `render --plain` shows.
    void draw_lit(const LabState& state, Viewport viewport);

    // The surface as the state's overlays ask: lit or as the angle-error heatmap, and in split
    // view the left part with the correct normal transform and the right part as chosen.
    void draw_scene(const LabState& state, Viewport viewport);

    // clear + draw_lit over the whole framebuffer.
    void draw_surface(const LabState& state, glm::ivec2 size);

    // The pixels of the current framebuffer, top row first.
    static Image read_pixels(glm::ivec2 size);

private:
    // One program per shading model and heatmap, compiled when first needed.
    ShaderProgram& surface_program(Shading shading, bool heatmap);
    void draw_surface_pass(const LabState& state, Viewport viewport, bool heatmap);

    std::filesystem::path shader_directory_;
    std::map<std::pair<Shading, bool>, std::unique_ptr<ShaderProgram>> programs_;
    std::unique_ptr<GpuMesh> mesh_;
};

}  // namespace shadelab
