// The 3D overlays over the lit surface, in world coordinates: solid arrows (the n, l, v, r, h
// gizmos) with an x-ray of their hidden parts, lines (normal hedgehogs), and the light's marker.
#pragma once
#include "core/mesh.h"
#include "render/overlay_mode.h"
#include "render/shader_program.h"

#include <vector>

namespace shadelab {

struct Arrow {
    glm::vec3 origin;     // where the arrow starts (a point on the surface)
    glm::vec3 direction;  // need not be unit; zero -> not drawn
    float length;         // world units, along normalize(direction)
    glm::vec3 color;      // linear RGB
};

struct LineSegment {
    glm::vec3 a, b;
    glm::vec3 color;  // linear RGB
};

// How the overlays look on screen, in pixels of the viewport they are drawn into. Lines have real
// width (quads: the core profile draws GL lines 1 pixel wide), solids a dark or light outline so
// that they read on any background, and no arrow is thinner than min_shaft_radius. The ui layer
// scales these with the UI scale and the output's size.
struct OverlayStyle {
    glm::ivec2 viewport{1};
    float line_width = 1.5f;
    float outline_width = 1.25f;  // 0: no outline
    float min_shaft_radius = 1.5f;
    glm::vec3 outline_color{0.0f};
};

// Each draw call leaves the GL state it found (depth, culling, blending, program, bindings).
class OverlayRenderer {
public:
    explicit OverlayRenderer(const std::filesystem::path& shader_directory);  // throws ShaderError
    ~OverlayRenderer();
    OverlayRenderer(const OverlayRenderer&) = delete;
    OverlayRenderer& operator=(const OverlayRenderer&) = delete;

    // Solid, outlined arrows lit by a fixed headlight; their parts behind the scene show at 35%
    // brightness.
    void draw_arrows(const std::vector<Arrow>& arrows, const glm::mat4& view_projection, glm::vec3 eye,
                     const OverlayStyle& style);
    // Depth-tested lines style.line_width pixels wide, one colour per segment.
    void draw_lines(const std::vector<LineSegment>& lines, const glm::mat4& view_projection, const OverlayStyle& style);
    // An emissive, outlined sphere with a faint halo ring facing the camera.
    void draw_marker(glm::vec3 position, float radius, glm::vec3 color, const glm::mat4& view_projection, glm::vec3 eye,
                     const OverlayStyle& style);

    // The uniforms set that the programs never declare (ShaderProgram::undeclared_uniforms).
    std::vector<std::string> undeclared_uniforms() const;

private:
    struct Shape {  // a static triangle list, position and normal per corner
        GLuint vertex_array = 0;
        GLuint buffer = 0;
        GLsizei triangles = 0;
    };
    static Shape upload(const Mesh& mesh);
    // Sets up the solids program and the GL state for opaque, culled, depth-tested overlays.
    void use_solids(const glm::mat4& view_projection, glm::vec3 eye, OverlayMode mode, const OverlayStyle& style);
    // Draws the outline of triangles [first, first + count) of shape: its back faces pushed out by
    // the outline width on screen, in the outline colour, behind the shape drawn next.
    void draw_outline(const Shape& shape, const glm::mat4& model, GLsizei first, GLsizei count,
                      const OverlayStyle& style, OverlayMode then);
    static void release(Shape& shape);
    // Draws triangles [first, first + count) of shape with u_model = model.
    void draw(const Shape& shape, const glm::mat4& model, GLsizei first, GLsizei count);

    ShaderProgram solids_;  // overlay.vert/.frag
    ShaderProgram lines_;   // lines.vert/.frag
    Shape arrow_, sphere_, halo_;
    GLsizei arrow_shaft_triangles_ = 0;  // the shaft comes first in arrow_, then the head
    // Lines: one quad (a triangle strip of 4 corners) drawn per segment, the segments as instances.
    GLuint line_vertex_array_ = 0, line_corners_ = 0, line_buffer_ = 0;
    GLsizeiptr line_capacity_ = 0;  // bytes allocated in line_buffer_
};

}  // namespace shadelab
