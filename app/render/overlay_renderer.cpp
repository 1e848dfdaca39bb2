// Arrows draw in two passes: first the parts behind the scene (depth test GL_GREATER, no depth
// writes, dimmed), then the visible parts (GL_LESS, depth writes) over them. With back faces
// culled, drawing the arrow's convex part nearer the eye last makes the x-ray exact.
#include "render/overlay_renderer.h"

#include "render/arrow_geometry.h"
#include "render/overlay_mode.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <glm/gtc/matrix_transform.hpp>

namespace shadelab {

namespace {

constexpr float kXrayBrightness = 0.35f;
constexpr int kMarkerTessellation = 32;
constexpr float kHaloSize = 2.4f;  // half-width of the halo's square, in marker radii

// World units per pixel at a world point, for a perspective view_projection whose view part
// turns by an orthonormal rotation: clip w is the point's depth, and the length of the projection's
// y row is 1 / tan(fovy / 2).
float world_per_pixel(const glm::mat4& view_projection, glm::vec3 point, const OverlayStyle& style) {
    const float w = (view_projection * glm::vec4(point, 1.0f)).w;
    const float y_scale = glm::length(glm::vec3(view_projection[0][1], view_projection[1][1], view_projection[2][1]));
    return std::max(w, 0.0f) * 2.0f / (float(style.viewport.y) * std::max(y_scale, 1e-6f));
}

// Saves the GL state the overlays change, and restores it when it goes out of scope.
class SavedState {
public:
    SavedState() = default;
    ~SavedState() {
        set_enabled(GL_DEPTH_TEST, depth_test_);
        set_enabled(GL_CULL_FACE, cull_face_);
        set_enabled(GL_BLEND, blend_[0]);
        glDepthMask(depth_mask_);
        glDepthFunc(GLenum(depth_func_));
        glCullFace(GLenum(cull_face_mode_));
        glFrontFace(GLenum(front_face_));
        glBlendFuncSeparate(GLenum(blend_[1]), GLenum(blend_[2]), GLenum(blend_[3]), GLenum(blend_[4]));
        glUseProgram(GLuint(program_));
        glBindVertexArray(GLuint(vertex_array_));
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(array_buffer_));
    }
    SavedState(const SavedState&) = delete;
    SavedState& operator=(const SavedState&) = delete;

private:
    static GLint get(GLenum name) {
        GLint value = 0;
        glGetIntegerv(name, &value);
        return value;
    }
    static void set_enabled(GLenum capability, GLint on) { on ? glEnable(capability) : glDisable(capability); }

    GLint depth_test_ = glIsEnabled(GL_DEPTH_TEST), cull_face_ = glIsEnabled(GL_CULL_FACE);
    GLboolean depth_mask_ = GLboolean(get(GL_DEPTH_WRITEMASK));
    GLint depth_func_ = get(GL_DEPTH_FUNC), cull_face_mode_ = get(GL_CULL_FACE_MODE), front_face_ = get(GL_FRONT_FACE);
    // enabled, then the source and destination factors for RGB and for alpha
    std::array<GLint, 5> blend_ = {glIsEnabled(GL_BLEND), get(GL_BLEND_SRC_RGB), get(GL_BLEND_DST_RGB),
                                   get(GL_BLEND_SRC_ALPHA), get(GL_BLEND_DST_ALPHA)};
    GLint program_ = get(GL_CURRENT_PROGRAM), vertex_array_ = get(GL_VERTEX_ARRAY_BINDING),
          array_buffer_ = get(GL_ARRAY_BUFFER_BINDING);
};

}  // namespace

OverlayRenderer::OverlayRenderer(const std::filesystem::path& shader_directory)
    : solids_(shader_directory, "overlay.vert", "overlay.frag"), lines_(shader_directory, "lines.vert", "lines.frag") {
    const ArrowMesh arrow = make_unit_arrow();
    arrow_ = upload(arrow.mesh);
    arrow_shaft_triangles_ = GLsizei(arrow.shaft_triangles);
    sphere_ = upload(make_sphere(kMarkerTessellation));
    halo_ = upload(make_plane(1));

    glGenVertexArrays(1, &line_vertex_array_);
    glBindVertexArray(line_vertex_array_);
    // The quad's corners: x 0 at a segment's start and 1 at its end, y -1 and 1 across it.
    const glm::vec2 corners[4] = {{0, -1}, {0, 1}, {1, -1}, {1, 1}};
    glGenBuffers(1, &line_corners_);
    glBindBuffer(GL_ARRAY_BUFFER, line_corners_);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    glGenBuffers(1, &line_buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
    const std::size_t offsets[3] = {offsetof(LineSegment, a), offsetof(LineSegment, b), offsetof(LineSegment, color)};
    for (GLuint i = 0; i < 3; ++i) {
        glEnableVertexAttribArray(i + 1);
        glVertexAttribPointer(i + 1, 3, GL_FLOAT, GL_FALSE, sizeof(LineSegment),
                              reinterpret_cast<const void*>(offsets[i]));
        glVertexAttribDivisor(i + 1, 1);  // one segment per instance
    }
    glBindVertexArray(0);
}

OverlayRenderer::~OverlayRenderer() {
    release(arrow_);
    release(sphere_);
    release(halo_);
    glDeleteBuffers(1, &line_buffer_);
    glDeleteBuffers(1, &line_corners_);
    glDeleteVertexArrays(1, &line_vertex_array_);
}

OverlayRenderer::Shape OverlayRenderer::upload(const Mesh& mesh) {
    std::vector<glm::vec3> corners;  // position, normal, position, normal, ...
    corners.reserve(mesh.triangles.size() * 6);
    for (const glm::uvec3& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) {
            corners.push_back(mesh.positions[t[i]]);
            corners.push_back(mesh.normals[t[i]]);
        }
    Shape shape;
    shape.triangles = GLsizei(mesh.triangles.size());
    glGenVertexArrays(1, &shape.vertex_array);
    glBindVertexArray(shape.vertex_array);
    glGenBuffers(1, &shape.buffer);
    glBindBuffer(GL_ARRAY_BUFFER, shape.buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(glm::vec3)), corners.data(), GL_STATIC_DRAW);
    for (GLuint i = 0; i < 2; ++i) {
        glEnableVertexAttribArray(i);
        glVertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, 2 * sizeof(glm::vec3),
                              reinterpret_cast<const void*>(i * sizeof(glm::vec3)));
    }
    glBindVertexArray(0);
    return shape;
}

std::vector<std::string> OverlayRenderer::undeclared_uniforms() const {
    return shadelab::undeclared_uniforms({&solids_, &lines_});
}

void OverlayRenderer::release(Shape& shape) {
    glDeleteBuffers(1, &shape.buffer);
    glDeleteVertexArrays(1, &shape.vertex_array);
    shape = {};
}

void OverlayRenderer::draw(const Shape& shape, const glm::mat4& model, GLsizei first, GLsizei count) {
    solids_.set("u_model", model);
    solids_.set("u_normal_matrix", glm::transpose(glm::inverse(glm::mat3(model))));
    glBindVertexArray(shape.vertex_array);
    glDrawArrays(GL_TRIANGLES, 3 * first, 3 * count);
}

// Depth-tested, back faces culled, opaque: the state every solid overlay starts from.
void OverlayRenderer::use_solids(const glm::mat4& view_projection, glm::vec3 eye, OverlayMode mode,
                                 const OverlayStyle& style) {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    solids_.use();
    solids_.set("u_view_projection", view_projection);
    solids_.set("u_eye", eye);
    solids_.set("u_mode", int(mode));
    solids_.set("u_viewport_size", glm::vec2(style.viewport));
    solids_.set("u_outline_width", 0.0f);
}

void OverlayRenderer::draw_outline(const Shape& shape, const glm::mat4& model, GLsizei first, GLsizei count,
                                   const OverlayStyle& style, OverlayMode then) {
    if (!(style.outline_width > 0.0f)) return;
    glCullFace(GL_FRONT);
    solids_.set("u_mode", int(OverlayMode::Outline));
    solids_.set("u_outline_width", style.outline_width);
    solids_.set("u_color", style.outline_color);
    draw(shape, model, first, count);
    glCullFace(GL_BACK);
    solids_.set("u_mode", int(then));
    solids_.set("u_outline_width", 0.0f);
}

void OverlayRenderer::draw_arrows(const std::vector<Arrow>& arrows, const glm::mat4& view_projection, glm::vec3 eye,
                                  const OverlayStyle& style) {
    struct Placed {
        glm::mat4 model;
        glm::vec3 color;
        bool head_nearer;  // the eye is on the tip's side of the plane between shaft and head
    };
    std::vector<Placed> placed;
    for (const Arrow& arrow : arrows) {
        const glm::vec3 middle = arrow.origin + 0.5f * arrow.length * glm::normalize(arrow.direction);
        const float thinnest = style.min_shaft_radius * world_per_pixel(view_projection, middle, style);
        if (const auto model = arrow_model_matrix(arrow.origin, arrow.direction, arrow.length, thinnest)) {
            const glm::vec3 head_base = arrow.origin + (1.0f - kArrowHeadLength) * glm::vec3((*model)[2]);
            placed.push_back({*model, arrow.color, glm::dot(eye - head_base, glm::vec3((*model)[2])) > 0.0f});
        }
    }
    if (placed.empty()) return;

    const SavedState saved;
    use_solids(view_projection, eye, OverlayMode::Headlight, style);
    const auto draw_arrow = [&](const Placed& p) {  // the nearer part last
        const auto shaft = [&] { draw(arrow_, p.model, 0, arrow_shaft_triangles_); };
        const auto head = [&] {
            draw(arrow_, p.model, arrow_shaft_triangles_, arrow_.triangles - arrow_shaft_triangles_);
        };
        if (p.head_nearer) {
            shaft();
            head();
        } else {
            head();
            shaft();
        }
    };

    glDepthMask(GL_FALSE);  // the x-ray: only where the scene hides the arrow
    glDepthFunc(GL_GREATER);
    for (const Placed& p : placed) {
        solids_.set("u_color", kXrayBrightness * p.color);
        draw_arrow(p);
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    for (const Placed& p : placed) {  // each outline just behind its arrow, so a nearer arrow covers both
        draw_outline(arrow_, p.model, 0, arrow_.triangles, style, OverlayMode::Headlight);
        solids_.set("u_color", p.color);
        draw_arrow(p);
    }
}

void OverlayRenderer::draw_lines(const std::vector<LineSegment>& lines, const glm::mat4& view_projection,
                                 const OverlayStyle& style) {
    if (lines.empty()) return;
    const SavedState saved;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    lines_.use();
    lines_.set("u_view_projection", view_projection);
    lines_.set("u_viewport_size", glm::vec2(style.viewport));
    lines_.set("u_width", style.line_width);
    glBindVertexArray(line_vertex_array_);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
    const auto bytes = GLsizeiptr(lines.size() * sizeof(LineSegment));
    if (bytes > line_capacity_) {
        line_capacity_ = std::max(bytes, 2 * line_capacity_);
        glBufferData(GL_ARRAY_BUFFER, line_capacity_, nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, lines.data());
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(lines.size()));
}

void OverlayRenderer::draw_marker(glm::vec3 position, float radius, glm::vec3 color, const glm::mat4& view_projection,
                                  glm::vec3 eye, const OverlayStyle& style) {
    if (!(radius > 0.0f)) return;
    const SavedState saved;
    use_solids(view_projection, eye, OverlayMode::Emissive, style);
    glDepthFunc(GL_LESS);
    const glm::mat4 at = glm::translate(glm::mat4(1.0f), position);
    const glm::mat4 sphere = glm::scale(at, glm::vec3(radius));
    draw_outline(sphere_, sphere, 0, sphere_.triangles, style, OverlayMode::Emissive);
    solids_.set("u_color", color);
    draw(sphere_, sphere, 0, sphere_.triangles);

    const glm::vec3 to_eye = eye - position;
    if (!(glm::length(to_eye) > radius)) return;  // the eye is inside the marker: no halo
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    solids_.set("u_mode", int(OverlayMode::Halo));
    const glm::mat4 facing = at * glm::mat4(frame_along(glm::normalize(to_eye)));
    draw(halo_, glm::scale(facing, glm::vec3(kHaloSize * radius)), 0, halo_.triangles);
}

}  // namespace shadelab
