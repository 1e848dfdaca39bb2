// Normal maps: images of tangent-space normals (x along T, y along B, z along N, so +z points out
// of the surface), the built-in procedural ones and PNG files, and how one is sampled. The CPU
// reference samples with sample_normal_map; the GPU samples the same texels with a GL sampler set
// to match (bilinear, wrap mode repeat, no mipmaps: render/normal_map_texture.h).
#pragma once
#include "core/lab_state.h"
#include "core/mesh.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {

// Texels in rows, row 0 at v = 0 (the bottom row of a PNG, as OpenGL's texture rows run), each a
// unit tangent-space normal with z > 0.
struct NormalMap {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> texels;  // width * height
    glm::vec3 texel(int x, int y) const { return texels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// {"none", "bumps", "bricks", "waves"}: the words normal_map accepts besides a PNG path.
const std::vector<std::string>& builtin_normal_map_names();
bool is_builtin_normal_map(const std::string& name);
// Precondition: is_builtin_normal_map(name) and name != "none". Each is one tile: bumps a 2 x 2
// grid of round bumps, bricks 4 courses of 2 bricks (every other course shifted by half a brick)
// with bevelled mortar joints, waves 2 ridges along u; normals from the height field's slopes.
NormalMap make_builtin_normal_map(const std::string& name);

// A PNG whose RGB holds the normal as (x, y, z) = 2 RGB / 255 - 1 (the bluish images of baking
// tools, OpenGL convention: green along +B); each texel is made unit. On failure, error says what
// was wrong and what is accepted.
std::shared_ptr<const NormalMap> load_normal_map_png(const std::filesystem::path& path, std::string& error);

// The map that settings.source names: nullptr for none, or when a file cannot be used (error says
// why). Built-in maps are made once, files read once per path (later calls share the first result).
std::shared_ptr<const NormalMap> find_normal_map(const std::string& source, std::string& error);

// Bilinear between the four texels around uv (texel centres at (i + 0.5) / width), wrapping
// around at every edge (repeat); not normalised, as the GPU's sampler returns it.
glm::vec3 sample_normal_map(const NormalMap& map, glm::vec2 uv);

// The normal the lighting uses, in tangent coordinates: the sample at uv * tiling with its x and y
// scaled by strength, made unit. shaders/surface.frag's mapped_normal is the same.
glm::vec3 mapped_normal(const NormalMap& map, const NormalMapSettings& settings, glm::vec2 uv);

// How Phong shading uses the mesh's tangent frame. Flat and Gouraud shading light once per triangle
// or vertex with its own normal, which is (0,0,1) in tangent coordinates: they use no map, and
// in tangent space they light as in eye space (the same numbers). So does a mesh without a frame.
struct NormalMapping {
    std::shared_ptr<const NormalMap> map;  // null: the interpolated normal as it is
    bool tangent_space = false;            // l and v into each vertex's T, B, N; n the map's (or (0,0,1))
    bool without_tbn = false;              // mistake.map_without_tbn
};
NormalMapping normal_mapping(const LabState& state, bool mesh_has_tangent_frame);

// What a state asks of its mesh and its map, as errors naming the file: the map must load, and a
// normal map or tangent space needs texture coordinates (an OBJ whose every face corner names a vt).
std::vector<std::string> normal_map_errors(const LabState& state, const Mesh& mesh);

}  // namespace shadelab
