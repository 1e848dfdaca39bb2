// Where the labels of the view go, in pixels (top-left origin), so that no two overlap, none
// leaves the view and none covers a legend: each is tried beside its anchor (an arrow's tip),
// first beyond the tip along the arrow, then turning away from it and moving further out, and
// the nearest free place wins (covering another arrow costs extra). Labels whose anchors
// coincide (arrows seen end-on, or lying along each other) become one label first.
#pragma once
#include "core/rect.h"

#include <optional>
#include <string>
#include <vector>

namespace shadelab {

struct LabelPart {
    std::string text;
    std::optional<glm::vec3> color;  // nullopt: the plain text colour (a separator)
};

struct LabelRequest {
    std::vector<LabelPart> parts;  // one, or several for a combined label ("n", " = ", "h")
    glm::vec2 anchor{0.0f};        // what the label names: an arrow's tip
    glm::vec2 away{0.0f};          // the way the arrow points on screen (any length; zero: none)
    glm::vec3 direction{0.0f};     // the way it points in 3D (unit; zero for a marker)
};

struct LabelSegment {  // an arrow on screen, which labels would rather not cover
    glm::vec2 from, to;
};

// Merges the labels whose anchors lie within distance of each other into one, in order: "n = h"
// when their arrows point the same way (within 2 degrees), "n, v" when they only meet on screen.
std::vector<LabelRequest> merge_coincident(const std::vector<LabelRequest>& labels, float distance);

struct LabelPlace {
    Rect rect;
    bool free = true;  // false: no free place was found, and rect is the first one inside bounds
};

// One place per label (sizes[i] is label i's), in order: earlier labels get the better places.
// gap: the room between a label and its anchor, and between labels. A label that finds no free
// place (a view too small for it) is put at its first place inside bounds.
std::vector<LabelPlace> place_labels(const std::vector<LabelRequest>& labels, const std::vector<glm::vec2>& sizes,
                                     const Rect& bounds, const std::vector<Rect>& obstacles,
                                     const std::vector<LabelSegment>& arrows, float gap);

}  // namespace shadelab
