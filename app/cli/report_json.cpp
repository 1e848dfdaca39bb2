#include "cli/report_json.h"

#include "core/params.h"

#include <nlohmann/json.hpp>

namespace shadelab {

static nlohmann::json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

std::string report_json(const LabState& state, const Readout& r, std::optional<glm::vec3> pixel_color,
                        const std::vector<std::string>& warnings) {
    nlohmann::json j;
    j["hit"] = r.hit;
    j["pixel"] = {r.pixel.x, r.pixel.y};
    j["shading"] = find_param("shading")->format(state);
    j["lighting"] = find_param("lighting")->format(state);
    j["viewer"] = find_param("viewer")->format(state);
    j["space"] = space_name(r.space);
    j["warnings"] = warnings;
    if (r.hit) {
        const SurfaceSample& s = r.sample;
        const LightSample& light = r.selected_light();  // l, r, h and the terms: the selected light's
        j["triangle"] = r.at.triangle;
        j["barycentric"] = vec(r.at.barycentric);
        j["object_position"] = vec(r.at.object_position);
        j["world_position"] = vec(r.at.world_position);
        j["position"] = vec(s.position);
        j["n"] = vec(s.n);
        j["light"] = r.light + 1;
        j["l"] = vec(light.l);
        j["v"] = vec(s.v);
        j["r"] = vec(light.terms.r);
        j["h"] = vec(light.terms.h);
        j["n_dot_l"] = light.terms.n_dot_l;
        j["r_dot_v"] = light.terms.r_dot_v;
        j["n_dot_h"] = light.terms.n_dot_h;
        j["specular_factor"] = light.terms.specular_factor;
        j["ambient"] = vec(light.terms.ambient);
        j["diffuse"] = vec(light.terms.diffuse);
        j["specular"] = vec(light.terms.specular);
        j["lit_color"] = vec(s.lit_color);  // all the lights at this point, before the shading model
        j["color"] = vec(s.color);          // what the shading model gives here
        j["faces_away_from_light"] = r.faces_away_from_light;
        j["faces_away_from_viewer"] = r.faces_away_from_viewer;
    }
    if (pixel_color) j["pixel_color"] = vec(*pixel_color);
    return j.dump(2) + "\n";
}

}  // namespace shadelab
