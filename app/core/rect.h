// An axis-aligned rectangle of the picture in pixels, top-left origin (y grows downwards), as the
// labels, legends and panes of the view are placed.
#pragma once
#include <algorithm>
#include <glm/glm.hpp>

namespace shadelab {

struct Rect {
    glm::vec2 min{0.0f}, max{0.0f};

    static Rect around(glm::vec2 centre, glm::vec2 size) { return {centre - 0.5f * size, centre + 0.5f * size}; }
    glm::vec2 size() const { return max - min; }
    glm::vec2 centre() const { return 0.5f * (min + max); }
    Rect grown(float by) const { return {min - glm::vec2(by), max + glm::vec2(by)}; }
    // Interiors meet (rectangles that only touch do not overlap).
    bool overlaps(const Rect& o) const {
        return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y;
    }
    bool contains(glm::vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
    bool contains(const Rect& o) const { return contains(o.min) && contains(o.max); }
    // Whether the segment from a to b passes through the rectangle (Liang-Barsky clipping).
    bool meets(glm::vec2 a, glm::vec2 b) const {
        float enter = 0.0f, leave = 1.0f;
        const glm::vec2 d = b - a;
        for (int axis = 0; axis < 2; ++axis) {
            if (d[axis] == 0.0f) {
                if (a[axis] < min[axis] || a[axis] > max[axis]) return false;
                continue;
            }
            float t0 = (min[axis] - a[axis]) / d[axis], t1 = (max[axis] - a[axis]) / d[axis];
            if (t0 > t1) std::swap(t0, t1);
            enter = std::max(enter, t0);
            leave = std::min(leave, t1);
        }
        return enter <= leave;
    }
};

}  // namespace shadelab
