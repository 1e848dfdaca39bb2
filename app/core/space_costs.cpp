#include "core/space_costs.h"

#include <algorithm>
#include <numeric>

namespace shadelab {

static int total(const std::vector<CostItem>& items) {
    return std::accumulate(items.begin(), items.end(), 0,
                           [](int sum, const CostItem& c) { return sum + c.multiplications; });
}

int SpaceCost::vertex_total() const { return total(per_vertex); }
int SpaceCost::frame_total() const { return total(per_frame); }

// A light into the space: free when it already lives there. name: "L", or "L2" among several.
static CostItem light_cost(Space space, LightAttach light, const std::string& name) {
    const bool native = (space == Space::Object && light == LightAttach::Object) ||
                        (space == Space::World && light == LightAttach::World) ||
                        ((space == Space::Eye || space == Space::Tangent) && light == LightAttach::Camera);
    if (native) return {name + " given in this space", 0};
    switch (space) {
        case Space::Object: return {name + "_m = M^-1 " + name, 1};
        case Space::World: return {name + "_w = M " + name + " or V^-1 " + name, 1};
        case Space::Eye:
        case Space::Tangent: return {name + "_e = V " + name + "_w or VM " + name + "_m", 1};
        case Space::Clip: return {name + "_c = P V " + name + "_w", 1};
    }
    return {"", 0};
}

static CostItem viewer_cost(Space space, Viewer viewer) {
    const bool local = viewer == Viewer::Local;
    switch (space) {
        case Space::Object: return local ? CostItem{"e_m = (VM)^-1 [0,0,0,1]", 1} : CostItem{"v_m = M^-1 (-look)", 1};
        case Space::World: return local ? CostItem{"e_w = V^-1 [0,0,0,1]", 1} : CostItem{"v_w = V^-1 [0,0,1,0]", 1};
        case Space::Eye:
        case Space::Tangent:
            return local ? CostItem{"e_e = 0: the eye is the origin", 0} : CostItem{"v_e = (0,0,1)", 0};
        case Space::Clip: return {"v_c = (0,0,-1): the eye is at infinity", 0};
    }
    return {"", 0};
}

SpaceCost space_cost(const LabState& state) {
    const Space space = state.space;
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
        case Space::Tangent:
            // Eye space's three, the tangent, then l and v into the frame (B = s n x T is a cross
            // product, no matrix).
            c.per_vertex = {{"p_e = VM p_m", 1},
                            {"gl_Position = P p_e", 1},
                            {"n_e = N n_m (N: the normal matrix of VM)", 1},
                            {"T_e = VM T_m", 1}};
            break;
    }
    const int lights = std::clamp(state.light_count, 1, kMaxLights);
    if (space == Space::Tangent) {
        for (int i = 0; i < lights; ++i)
            c.per_vertex.push_back(
                {lights == 1 ? "l_t = [T B n]^T l_e"
                             : "l" + std::to_string(i + 1) + "_t = [T B n]^T l" + std::to_string(i + 1) + "_e",
                 1});
        c.per_vertex.push_back({"v_t = [T B n]^T v_e", 1});
    }
    for (int i = 0; i < lights; ++i) {
        const std::string name = lights == 1 ? "L" : "L" + std::to_string(i + 1);
        c.per_frame.push_back(light_cost(space, state.lights[std::size_t(i)].attach, name));
    }
    c.per_frame.push_back(viewer_cost(space, state.viewer));
    return c;
}

}  // namespace shadelab
