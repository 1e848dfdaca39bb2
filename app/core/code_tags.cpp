#include "core/code_tags.h"

#include "core/lighting.h"

#include <algorithm>

namespace shadelab {

using S = const LabState&;
using F = const LightingFrame&;

const std::vector<CodeTag>& code_tags() {
    static const std::vector<CodeTag> tags{
        {"lighting.glsl:no_divide_by_w", "the point as the space's matrix gives it",
         [](S, F f) { return !f.divide_by_w; }},
        {"lighting.glsl:divide_by_w", "clip space: the point divided by w", [](S, F f) { return f.divide_by_w; }},
        {"lighting.glsl:local_viewer", "v = (e - p) / |e - p|, towards the eye", [](S, F f) { return f.local_viewer; }},
        {"lighting.glsl:infinite_viewer", "v the same everywhere", [](S, F f) { return !f.local_viewer; }},
        {"lighting.glsl:reflection", "r = 2 (n.l) n - l"},
        {"lighting.glsl:halfway", "h = (l + v) / |l + v|", [](S s, F) { return lighting_inputs(s).normalize_halfway; }},
        {"lighting.glsl:halfway_mistake", "the classic mistake h = (l + v) / 2",
         [](S s, F) { return !lighting_inputs(s).normalize_halfway; }},
        {"lighting.glsl:phong", "Phong: the specular factor from r.v",
         [](S s, F) { return lighting_inputs(s).model == Lighting::Phong; }},
        {"lighting.glsl:blinn_phong", "Blinn-Phong: the specular factor from n.h",
         [](S s, F) { return lighting_inputs(s).model == Lighting::BlinnPhong; }},
        {"lighting.glsl:ambient", "ka C L"},
        {"lighting.glsl:diffuse", "kd max(0, n.l) C L"},
        {"lighting.glsl:specular", "[n.l > 0] ks S L"},
        {"surface.vert:normal_matrix", "the normal taken into the lighting space by the normal matrix"},
        {"surface.frag:renormalize", "the interpolated normal made unit again",
         [](S s, F) { return !s.mistake.no_renormalize; }},
        {"surface.frag:no_renormalize", "the classic mistake: the interpolated normal as it comes",
         [](S s, F) { return s.mistake.no_renormalize; }},
    };
    return tags;
}

const CodeTag* find_code_tag(std::string_view name) {
    const auto& tags = code_tags();
    const auto found = std::find_if(tags.begin(), tags.end(), [&](const CodeTag& t) { return t.name == name; });
    return found == tags.end() ? nullptr : &*found;
}

std::vector<std::string> code_tag_names() {
    std::vector<std::string> names;
    for (const CodeTag& t : code_tags()) names.push_back(t.name);
    return names;
}

}  // namespace shadelab
