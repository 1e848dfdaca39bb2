#include "ui/label_layout.h"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <limits>
#include <optional>

namespace shadelab {

namespace {

constexpr int kRings = 8;  // distances tried from the anchor
// Turns from the preferred direction, in order: ahead, then either side further and further.
constexpr float kTurnsDegrees[] = {0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180};

glm::vec2 turned(glm::vec2 direction, float degrees) {
    const float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
    return {c * direction.x - s * direction.y, s * direction.x + c * direction.y};
}

// The rectangle of size whose nearest edge is distance from anchor along direction (unit).
Rect beside(glm::vec2 anchor, glm::vec2 direction, float distance, glm::vec2 size) {
    const float reach = std::abs(direction.x) * size.x * 0.5f + std::abs(direction.y) * size.y * 0.5f;
    return Rect::around(anchor + direction * (distance + reach), size);
}

}  // namespace

std::vector<LabelRequest> merge_coincident(const std::vector<LabelRequest>& labels, float distance) {
    const float same_way = std::cos(glm::radians(2.0f));
    std::vector<LabelRequest> merged;
    std::vector<int> members;  // how many labels each merged one holds (its anchor is their mean)
    for (const LabelRequest& label : labels) {
        bool joined = false;
        for (std::size_t i = 0; i < merged.size() && !joined; ++i) {
            if (glm::distance(merged[i].anchor, label.anchor) > distance) continue;
            const bool along = glm::dot(merged[i].direction, label.direction) > same_way;
            merged[i].parts.push_back({along ? " = " : ", ", std::nullopt});
            if (!along) merged[i].direction = glm::vec3(0.0f);
            merged[i].parts.insert(merged[i].parts.end(), label.parts.begin(), label.parts.end());
            merged[i].anchor = (merged[i].anchor * float(members[i]) + label.anchor) / float(members[i] + 1);
            ++members[i];
            joined = true;
        }
        if (joined) continue;
        merged.push_back(label);
        members.push_back(1);
    }
    return merged;
}

std::vector<LabelPlace> place_labels(const std::vector<LabelRequest>& labels, const std::vector<glm::vec2>& sizes,
                                     const Rect& bounds, const std::vector<Rect>& obstacles,
                                     const std::vector<LabelSegment>& arrows, float gap) {
    std::vector<LabelPlace> placed;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const LabelRequest& label = labels[i];
        const glm::vec2 size = sizes[i];
        const float length = glm::length(label.away);
        const glm::vec2 ahead = length > 1e-3f ? label.away / length : glm::normalize(glm::vec2(1.0f, -1.0f));
        const float ring = 0.6f * size.y + gap;
        const auto free = [&](const Rect& r) {
            if (!bounds.contains(r)) return false;
            const Rect spaced = r.grown(0.5f * gap);
            for (const LabelPlace& p : placed)
                if (spaced.overlaps(p.rect)) return false;
            for (const Rect& o : obstacles)
                if (spaced.overlaps(o)) return false;
            return true;
        };
        float best_cost = std::numeric_limits<float>::max();
        Rect best{};
        std::optional<Rect> first_inside;
        for (int k = 0; k < kRings; ++k) {
            const float distance = gap + float(k) * ring;
            for (const float turn : kTurnsDegrees) {
                const Rect r = beside(label.anchor, turned(ahead, turn), distance, size);
                if (!first_inside && bounds.contains(r)) first_inside = r;
                if (!free(r)) continue;
                float cost = distance + std::abs(turn) / 90.0f * size.y;
                for (const LabelSegment& arrow : arrows)
                    if (r.meets(arrow.from, arrow.to)) cost += 2.0f * size.y;
                if (cost < best_cost) {
                    best_cost = cost;
                    best = r;
                }
            }
        }
        if (best_cost < std::numeric_limits<float>::max()) {
            placed.push_back({best, true});
            continue;
        }
        // Nowhere free: the nearest place inside.
        const Rect r = first_inside.value_or(beside(label.anchor, ahead, gap, size));
        const glm::vec2 shift = glm::max(bounds.min - r.min, glm::vec2(0.0f)) -
                                glm::max(r.max - bounds.max, glm::vec2(0.0f));
        placed.push_back({Rect{r.min + shift, r.max + shift}, false});
    }
    return placed;
}

}  // namespace shadelab
