// What lighting in each space costs, counted in matrix-vector multiplications: per vertex (the
// point and normal into the space, and gl_Position, sharing products where the space allows)
// and per frame (the light and the eye, or the infinite viewer's v, into the space). Where the
// light lives (world, object, camera) decides which space gets it for free.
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

SpaceCost space_cost(Space space, LightAttach light, Viewer viewer);

}  // namespace shadelab
