#include "core/framing.h"

#include "core/transforms.h"

#include <cmath>
#include <optional>

namespace shadelab {

namespace {

constexpr float kLensStep = 0.01f;

// Where the point lands relative to the view's centre, in pixels with y down, at lens 1; nothing
// when it is not in front of the camera.
std::optional<glm::vec2> offset_from_centre(const glm::mat4& view_projection, glm::vec3 world, glm::vec2 half) {
    const glm::vec4 clip = view_projection * glm::vec4(world, 1.0f);
    if (!(clip.w > 1e-6f)) return std::nullopt;
    return glm::vec2(clip.x / clip.w * half.x, -clip.y / clip.w * half.y);
}

// The largest lens that keeps offset within the half-size less margin, per axis.
float lens_inside(glm::vec2 offset, glm::vec2 half, glm::vec2 margin) {
    float lens = 1.0f;
    for (int axis = 0; axis < 2; ++axis) {
        const float room = half[axis] - margin[axis];
        if (room <= 0.0f) return kMinLens;  // the view is too small for the margin: as wide as allowed
        if (std::abs(offset[axis]) > room) lens = std::min(lens, room / std::abs(offset[axis]));
    }
    return lens;
}

}  // namespace

Camera with_lens(const Camera& camera, float lens) {
    Camera widened = camera;
    widened.fov = glm::degrees(2.0f * std::atan(std::tan(glm::radians(camera.fov) * 0.5f) / lens));
    return widened;
}

float lens_of(const Camera& camera, const Camera& viewer) {
    return std::tan(glm::radians(camera.fov) * 0.5f) / std::tan(glm::radians(viewer.fov) * 0.5f);
}

float fitting_lens(const Camera& camera, glm::ivec2 view_size, const std::vector<FramingPoint>& points,
                   const std::vector<Rect>& reserved) {
    const float aspect = float(view_size.x) / float(view_size.y);
    const glm::mat4 view_projection = projection_matrix(camera, aspect) * view_matrix(camera);
    const glm::vec2 half = 0.5f * glm::vec2(view_size);
    struct Placed {
        glm::vec2 offset, margin;
    };
    std::vector<Placed> avoiding;
    float lens = 1.0f;
    for (const FramingPoint& p : points) {
        const auto offset = offset_from_centre(view_projection, p.world, half);
        if (!offset) continue;
        lens = std::min(lens, lens_inside(*offset, half, p.margin));
        if (p.avoid_reserved && !reserved.empty()) avoiding.push_back({*offset, p.margin});
    }
    lens = std::max(kMinLens, std::floor(lens / kLensStep) * kLensStep);
    const auto clear = [&](float candidate) {
        for (const Placed& p : avoiding) {
            const Rect room = Rect::around(half + candidate * p.offset, glm::vec2(2.0f * p.margin.y));
            for (const Rect& r : reserved)
                if (room.overlaps(r)) return false;
        }
        return true;
    };
    while (lens > kMinLens && !clear(lens)) lens = std::max(kMinLens, lens - kLensStep);
    return lens;
}

std::vector<FramingPoint> object_points(const Mesh& mesh, const glm::mat4& model, float view_scale) {
    std::vector<FramingPoint> points;
    points.reserve(mesh.positions.size());
    const glm::vec2 margin(kObjectMargin * view_scale);
    for (const glm::vec3& p : mesh.positions) points.push_back({glm::vec3(model * glm::vec4(p, 1.0f)), margin, false});
    return points;
}

}  // namespace shadelab
