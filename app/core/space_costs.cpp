#include "core/space_costs.h"

#include <numeric>

namespace shadelab {

static int total(const std::vector<CostItem>& items) {
    return std::accumulate(items.begin(), items.end(), 0,
                           [](int sum, const CostItem& c) { return sum + c.multiplications; });
}

int SpaceCost::vertex_total() const { return total(per_vertex); }
int SpaceCost::frame_total() const { return total(per_frame); }

// The light into the space: free when it already lives there.
static CostItem light_cost(Space space, LightAttach light) {
    const bool native = (space == Space::Object && light == LightAttach::Object) ||
                        (space == Space::World && light == LightAttach::World) ||
                        (space == Space::Eye && light == LightAttach::Camera);
    if (native) return {"L given in this space", 0};
    switch (space) {
        case Space::Object: return {"L_m = M^-1 L", 1};
        case Space::World: return {"L_w = M L or V^-1 L", 1};
        case Space::Eye: return {"L_e = V L_w or VM L_m", 1};
        case Space::Clip: return {"L_c = P V L_w", 1};
    }
    return {"", 0};
}

static CostItem viewer_cost(Space space, Viewer viewer) {
    const bool local = viewer == Viewer::Local;
    switch (space) {
        case Space::Object: return local ? CostItem{"e_m = (VM)^-1 [0,0,0,1]", 1} : CostItem{"v_m = M^-1 (-look)", 1};
        case Space::World: return local ? CostItem{"e_w = V^-1 [0,0,0,1]", 1} : CostItem{"v_w = V^-1 [0,0,1,0]", 1};
        case Space::Eye: return local ? CostItem{"e_e = 0: the eye is the origin", 0} : CostItem{"v_e = (0,0,1)", 0};
        case Space::Clip: return {"v_c = (0,0,-1): the eye is at infinity", 0};
    }
    return {"", 0};
}

SpaceCost space_cost(Space space, LightAttach light, Viewer viewer) {
    SpaceCost c;
    switch (space) {
        case Space::Object: c.per_vertex = {{"gl_Position = PVM p_m", 1}, {"p_m, n_m used as given", 0}}; break;
        case Space::World:
            c.per_vertex = {
                {"p_w = M p_m", 1}, {"gl_Position = PV p_w", 1}, {"n_w = N n_m (N: the normal matrix of M)", 1}};
            break;
        case Space::Eye:
            c.per_vertex = {
                {"p_e = VM p_m", 1}, {"gl_Position = P p_e", 1}, {"n_e = N n_m (N: the normal matrix of VM)", 1}};
            break;
        case Space::Clip:
            c.per_vertex = {{"p_c = PVM p_m (also gl_Position)", 1}, {"n_c = N n_m (N: the normal matrix of PVM)", 1}};
            break;
    }
    c.per_frame = {light_cost(space, light), viewer_cost(space, viewer)};
    return c;
}

}  // namespace shadelab
