// Framing the view to what it has to show. The camera of a state (or a lesson step) was chosen for
// some view; in a narrower one, between the lesson pane and the panel, the object or the arrows at
// the pick may fall outside. A lens then widens the field of view, never narrows it, just enough
// for every point that matters to project inside the view, at least its margin from the edges and
// clear of the rectangles reserved for legends. The lens changes only the picture: the lighting
// keeps state.camera (clip space included), as it does for the observer's camera.
#pragma once
#include "core/lab_state.h"
#include "core/mesh.h"
#include "core/rect.h"

#include <vector>

namespace shadelab {

constexpr float kMinLens = 0.35f;      // at most this much wider: about 2.9 times the field of view's tangent
constexpr float kObjectMargin = 3.0f;  // design points between the object and the view's edge

// A point that has to stay in sight: margin is the room it needs to the view's edges in pixels (a
// label's size beside an arrow's tip); with avoid_reserved a square margin.y wide each way around it
// must also stay clear of the reserved rectangles (a label's height: room for the label beside it).
struct FramingPoint {
    glm::vec3 world{0.0f};
    glm::vec2 margin{0.0f};
    bool avoid_reserved = false;
};

// The camera with its field of view widened by 1 / lens: every projected point moves towards the
// view's centre by the factor lens (tan(fov'/2) = tan(fov/2) / lens).
Camera with_lens(const Camera& camera, float lens);
// The lens with which with_lens(camera, lens) has viewer's field of view (1 when they are the same).
float lens_of(const Camera& camera, const Camera& viewer);

// The largest lens in [kMinLens, 1] (to 0.01) with which every point in front of the camera fits
// the view (view_size pixels; reserved in the view's own pixels, top-left origin).
float fitting_lens(const Camera& camera, glm::ivec2 view_size, const std::vector<FramingPoint>& points,
                   const std::vector<Rect>& reserved = {});

// The mesh's vertices placed by model, each kObjectMargin design points (times view_scale,
// pixels per design point) from the edges: the object's outline.
std::vector<FramingPoint> object_points(const Mesh& mesh, const glm::mat4& model, float view_scale);

}  // namespace shadelab
