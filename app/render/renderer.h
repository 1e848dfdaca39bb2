// Draws a frame of the lab into the current framebuffer: a frame is a function of the state,
// so the same state gives the same pixels in the window and headless.
#pragma once
#include "core/image.h"
#include "core/lab_state.h"
#include "core/normal_map.h"
#include "core/spaces.h"
#include "render/gpu_mesh.h"
#include "render/normal_map_texture.h"
#include "render/shader_program.h"

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace shadelab {

// A rectangle of the framebuffer in GL window coordinates (origin bottom-left), in pixels.
struct Viewport {
    glm::ivec2 origin{0};
    glm::ivec2 size{1};
    float aspect() const { return float(size.x) / float(size.y); }
};

// The compare view's divider in a viewport drawn from viewer: the framebuffer x where the left
// half ends and the right half begins (drawn_divider in core/compare.h).
float compare_divider_x(const LabState& state, Viewport viewport, const Camera& viewer);
// The framebuffer x of each place where two bands meet, left to right (drawn_band_edges): the
// divider, the two edges of three bands, or none with the compare view off.
std::vector<float> compare_band_edges_x(const LabState& state, Viewport viewport, const Camera& viewer);

// The program variant that draws a surface: one program is compiled for each. The lab's switches
// are defines too, not uniforms: a uniform's branch costs llvmpipe both sides per pixel, a define's
// is folded away (the README's Performance section). What a slider moves stays a uniform, so a
// drag never compiles.
struct SurfaceVariant {
    Shading shading = Shading::Phong;
    bool heatmap = false;                 // coloured by the angle-error heatmap instead of lit
    int lights = 1;                       // how many shine: the shaders' LIGHTS
    bool normal_map = false;              // NORMAL_MAP: the normal from the map, per pixel
    bool tangent_space = false;           // TANGENT_SPACE: l and v moved into T, B, N per vertex
    Lighting lighting = Lighting::Phong;  // LIGHTING
    bool normalize_halfway = true;        // NORMALIZE_HALFWAY (false: the classic mistake)
    bool divide_by_w = false;             // DIVIDE_BY_W (clip space)
    bool local_viewer = true;             // LOCAL_VIEWER
    bool renormalize = true;              // RENORMALIZE (false: the classic mistake)
    bool map_without_tbn = false;         // MAP_WITHOUT_TBN (the classic mistake)
    auto operator<=>(const SurfaceVariant&) const = default;
};
// The variant that draws a state (frame: its make_lighting_frame; mapping: its normal_mapping).
SurfaceVariant surface_variant(const LabState& state, const LightingFrame& frame, bool heatmap,
                               const NormalMapping& mapping);
// Its "#define ..." lines. The renderer compiles kSurfaceVertex and kSurfaceFragment with them, and
// the code pane shows load_shader_source(directory, file, surface_defines(variant)): the same text.
std::string surface_defines(const SurfaceVariant& variant);
inline constexpr const char* kSurfaceVertex = "surface.vert";
inline constexpr const char* kSurfaceFragment = "surface.frag";

class Renderer {
public:
    explicit Renderer(const std::filesystem::path& shader_directory);

    void set_mesh(const Mesh& mesh);  // uploads it; drawn until the next set_mesh

    // Clears the whole framebuffer to background.
    static void clear(glm::vec3 background, glm::ivec2 framebuffer_size);

    // The surface in a viewport, seen from viewer (the lighting keeps state.camera), as the state's
    // overlays ask: lit, or coloured by the angle-error heatmap; in the compare view each band (a
    // half, or one of three shading bands) as its band_state.
    void draw_surface(const LabState& state, Viewport viewport, const Camera& viewer);

    // clear, then the lit surface over the whole framebuffer (no heatmap; a compare view's bands
    // each as its band_state): what `render --plain` shows.
    void draw_lit_frame(const LabState& state, glm::ivec2 framebuffer_size, const Camera& viewer, glm::vec3 background);

    // The pixels of the current framebuffer, top row first.
    static Image read_pixels(glm::ivec2 size);
    // The colour of one pixel of the current framebuffer, in GL window coordinates.
    static glm::vec3 read_pixel(glm::ivec2 gl_pixel);

    // The uniforms set that the programs never declare (ShaderProgram::undeclared_uniforms).
    std::vector<std::string> undeclared_uniforms() const;

private:
    enum class Coloring { Lit, Heatmap };
    // One program per variant, compiled when first needed.
    ShaderProgram& surface_program(const SurfaceVariant& variant);
    // The mesh into viewport: once, or each band of a compare view with its band_state.
    void draw_bands(const LabState& state, Viewport viewport, const Camera& viewer, Coloring coloring);
    // The mesh once, into viewport, with the state's normal transform.
    void draw_mesh(const LabState& state, Viewport viewport, const Camera& viewer, Coloring coloring);

    std::filesystem::path shader_directory_;
    std::map<SurfaceVariant, std::unique_ptr<ShaderProgram>> programs_;
    std::unique_ptr<GpuMesh> mesh_;
    bool mesh_has_tangent_frame_ = false;
    std::unique_ptr<NormalMapTexture> normal_map_;  // the last map drawn with, kept until another is
    std::optional<float> closed_mesh_radius_;       // the mesh's bounding radius when back faces may be culled
};

}  // namespace shadelab
