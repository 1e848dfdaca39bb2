// Ray picking: the ray through a pixel, its first hit on the transformed mesh, and the readout
// there (the lighting vectors in the current space, their dot products, each term, the colour).
#pragma once
#include "core/mesh.h"
#include "core/shading.h"

#include <optional>
#include <vector>

namespace shadelab {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit
};

// The ray from the eye through the centre of pixel (column, row), origin at the top-left.
Ray pixel_ray(const Camera& camera, glm::ivec2 image_size, glm::vec2 pixel);

struct PickHit {
    std::size_t triangle = 0;
    glm::vec3 barycentric{1.0f, 0.0f, 0.0f};  // weights of the triangle's corners
    float distance = 0.0f;                    // along the ray, world units
    glm::vec3 object_position{0.0f};
    glm::vec3 world_position{0.0f};
};

// The nearest triangle of mesh (placed in the world by model) hit by the ray, either side.
std::optional<PickHit> pick(const Mesh& mesh, const glm::mat4& model, const Ray& ray);

// The point of the mesh nearest to object_point (object coordinates), as a hit on its triangle;
// nullopt for a mesh without triangles. This keeps a pick glued to the surface when the mesh or
// its tessellation changes.
std::optional<PickHit> closest_surface_point(const Mesh& mesh, glm::vec3 object_point);

struct Readout {
    bool hit = false;
    glm::ivec2 pixel{0};
    PickHit at;
    Space space = Space::Eye;  // the space actually used for lighting
    SurfaceSample sample;
    int light = 0;                        // the selected light, from 0: the one light() shows
    bool faces_away_from_light = false;   // n.l <= 0 for the selected light: none of its diffuse or specular
    bool faces_away_from_viewer = false;  // n.v <= 0
    float phong_factor = 0.0f;            // S of each lighting model there, max(0, r·v)^α and
    float blinn_factor = 0.0f;            // max(0, n·h)^α′ (the one in use is sample.terms.specular_factor)
    glm::vec3 light_position{0.0f};       // the selected light's position (w = 1) or direction (w = 0) in the space
    float light_clip_w = 0.0f;            // the light's clip-space w (-z in eye space): <= 0 on or behind the eye plane
    std::optional<glm::vec3> eye;         // the eye's position in the space; none in clip space (it is at infinity)
    std::optional<float> normal_error;    // degrees between the normal in use and M^-T's, in the world (as the heatmap)
    std::optional<glm::vec3> gpu_pixel;   // what the GPU drew there, before overlays: set by the frame that drew it
    const LightSample& selected_light() const { return sample.lights.at(std::size_t(light)); }
};

Readout make_readout(const LabState& state, const Mesh& mesh, glm::ivec2 image_size, glm::ivec2 pixel);
Readout make_readout(const LabState& state, const Mesh& mesh, glm::ivec2 image_size, const PickHit& hit);
// The readout at the state's pick (state.pick.position, glued to the nearest point of the mesh), in a
// view of view_size; hit is false when nothing is picked.
Readout readout_at_pick(const LabState& state, const Mesh& mesh, glm::ivec2 view_size);
// In the compare view, each band's readout at the pick, with its band_state (core/compare.h), by band;
// empty with the compare view off.
std::vector<Readout> band_readouts_at_pick(const LabState& state, const Mesh& mesh, glm::ivec2 view_size);

}  // namespace shadelab
