// What lighting in each space costs, counted in matrix-vector multiplications: per vertex (the
// point and normal into the space, and gl_Position, sharing products where the space allows)
// and per frame (each light, and the eye or the infinite viewer's v, into the space). Where a
// light lives (world, object, camera) decides which space gets it for free; a directional light
// costs the same product as a point light (its w = 0 only drops the translation).
#pragma once
#include "core/lab_state.h"

#include <string>
#include <vector>

namespace shadelab {

struct CostItem {
    std::string what;  // e.g. "n_w = M^-T n_m"
    int multiplications;
};

struct SpaceCost {
    std::vector<CostItem> per_vertex;
    std::vector<CostItem> per_frame;
    int vertex_total() const;
    int frame_total() const;
};

// For the state's space, viewer and lights (one per-frame item per light that shines).
SpaceCost space_cost(const LabState& state);

}  // namespace shadelab
