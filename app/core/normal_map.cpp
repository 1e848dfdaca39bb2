#include "core/normal_map.h"

#include "core/lighting.h"
#include "core/message_text.h"
#include "core/png_io.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>

namespace shadelab {

namespace {

constexpr int kBuiltinSize = 128;  // texels along each side of a built-in map
constexpr int kMaxFileSize = 8192;
constexpr float kPi = 3.14159265358979f;

// x, y in [0, 1) across the tile; each height field repeats at the tile's edges.
using HeightField = std::function<float(float x, float y)>;

float bumps(float x, float y) {
    // One round bump in each cell of a 2 x 2 grid: h = A (1 - (r/R)^2)^2 inside radius R.
    constexpr float amplitude = 0.12f, radius = 0.2f;
    const float dx = std::fmod(x, 0.5f) - 0.25f, dy = std::fmod(y, 0.5f) - 0.25f;
    const float q = 1.0f - (dx * dx + dy * dy) / (radius * radius);
    return q > 0.0f ? amplitude * q * q : 0.0f;
}

float bricks(float x, float y) {
    // 4 courses of 2 bricks, every other course shifted by a quarter tile; the mortar joints are
    // flat and low, the bricks' edges bevelled with slope 1 up to the flat top.
    constexpr float joint = 0.015f, bevel = 0.03f;
    const float course = y * 4.0f;
    const float shift = int(std::floor(course)) % 2 == 1 ? 0.25f : 0.0f;
    const float along = std::fmod(x + shift, 0.5f);
    const float to_joint = std::min(
        {along, 0.5f - along, (course - std::floor(course)) * 0.25f, (std::ceil(course) - course) * 0.25f});
    return std::clamp(to_joint - joint, 0.0f, bevel);
}

float waves(float x, float) {
    constexpr float amplitude = 0.07f;
    return amplitude * std::sin(2.0f * kPi * 2.0f * x);
}

// Normals from the height field's slopes, by central differences one texel either side:
// n = (-dh/dx, -dh/dy, 1), made unit.
NormalMap from_heights(const HeightField& height) {
    NormalMap map{kBuiltinSize, kBuiltinSize, {}};
    map.texels.reserve(std::size_t(kBuiltinSize) * kBuiltinSize);
    const float step = 1.0f / float(kBuiltinSize);
    const auto h = [&](float x, float y) { return height(x - std::floor(x), y - std::floor(y)); };
    for (int j = 0; j < kBuiltinSize; ++j)
        for (int i = 0; i < kBuiltinSize; ++i) {
            const float x = (float(i) + 0.5f) * step, y = (float(j) + 0.5f) * step;
            const float dh_dx = (h(x + step, y) - h(x - step, y)) / (2.0f * step);
            const float dh_dy = (h(x, y + step) - h(x, y - step)) / (2.0f * step);
            map.texels.push_back(glm::normalize(glm::vec3(-dh_dx, -dh_dy, 1.0f)));
        }
    return map;
}

const char* const kAccepted =
    "expected none, bumps, bricks, waves or a PNG file whose RGB is a tangent-space normal, (x, y, z) = 2 RGB/255 - 1, "
    "with blue above 127 (+z out of the surface)";

}  // namespace

const std::vector<std::string>& builtin_normal_map_names() {
    static const std::vector<std::string> names{"none", "bumps", "bricks", "waves"};
    return names;
}

bool is_builtin_normal_map(const std::string& name) {
    const auto& names = builtin_normal_map_names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

NormalMap make_builtin_normal_map(const std::string& name) {
    if (name == "bricks") return from_heights(bricks);
    if (name == "waves") return from_heights(waves);
    return from_heights(bumps);
}

std::shared_ptr<const NormalMap> load_normal_map_png(const std::filesystem::path& path, std::string& error) {
    const std::string file = in_quotes(path.string());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = file + ": no such file (" + kAccepted + ")";
        return nullptr;
    }
    const auto image = read_png(path);
    if (!image) {
        error = file + ": cannot be read as a PNG image (" + kAccepted + ")";
        return nullptr;
    }
    if (image->width > kMaxFileSize || image->height > kMaxFileSize) {
        error = file + ": " + std::to_string(image->width) + " x " + std::to_string(image->height) +
                " texels is too large (at most " + std::to_string(kMaxFileSize) + " on each side)";
        return nullptr;
    }
    auto map = std::make_shared<NormalMap>();
    map->width = image->width;
    map->height = image->height;
    map->texels.reserve(std::size_t(map->width) * std::size_t(map->height));
    for (int y = map->height - 1; y >= 0; --y)  // the PNG's bottom row is v = 0
        for (int x = 0; x < map->width; ++x) {
            const std::uint8_t* p = image->at(x, y);
            const glm::vec3 n = glm::vec3(p[0], p[1], p[2]) * (2.0f / 255.0f) - 1.0f;
            if (!(n.z > 0.0f)) {
                error = file + ": the pixel at column " + std::to_string(x) + ", row " + std::to_string(y) +
                        " (from the top) has blue " + std::to_string(p[2]) +
                        ", so its normal does not point out of the surface: is it a normal map? (" + kAccepted + ")";
                return nullptr;
            }
            map->texels.push_back(glm::normalize(n));
        }
    return map;
}

std::shared_ptr<const NormalMap> find_normal_map(const std::string& source, std::string& error) {
    struct Loaded {
        std::shared_ptr<const NormalMap> map;
        std::string error;
    };
    static std::mutex mutex;
    static std::map<std::string, Loaded> loaded;
    if (source == "none") return nullptr;
    const std::lock_guard lock(mutex);
    auto it = loaded.find(source);
    if (it == loaded.end()) {
        Loaded l;
        if (is_builtin_normal_map(source)) l.map = std::make_shared<NormalMap>(make_builtin_normal_map(source));
        else l.map = load_normal_map_png(source, l.error);
        it = loaded.emplace(source, std::move(l)).first;
    }
    error = it->second.error;
    return it->second.map;
}

glm::vec3 sample_normal_map(const NormalMap& map, glm::vec2 uv) {
    const glm::vec2 size(map.width, map.height);
    const glm::vec2 at = uv * size - 0.5f;
    const glm::vec2 corner = glm::floor(at);
    const glm::vec2 f = at - corner;
    const auto wrap = [](float i, int n) { return int(((long long)(i) % n + n) % n); };
    const int x0 = wrap(corner.x, map.width), x1 = (x0 + 1) % map.width;
    const int y0 = wrap(corner.y, map.height), y1 = (y0 + 1) % map.height;
    const glm::vec3 bottom = glm::mix(map.texel(x0, y0), map.texel(x1, y0), f.x);
    const glm::vec3 top = glm::mix(map.texel(x0, y1), map.texel(x1, y1), f.x);
    return glm::mix(bottom, top, f.y);
}

glm::vec3 mapped_normal(const NormalMap& map, const NormalMapSettings& settings, glm::vec2 uv) {
    const glm::vec3 m = sample_normal_map(map, uv * settings.tiling);
    return safe_normalize(glm::vec3(glm::vec2(m) * settings.strength, m.z));
}

NormalMapping normal_mapping(const LabState& state, bool mesh_has_tangent_frame) {
    NormalMapping m;
    if (state.shading != Shading::Phong || !mesh_has_tangent_frame) return m;
    std::string error;
    m.map = find_normal_map(state.normal_map.source, error);
    m.tangent_space = state.space == Space::Tangent;
    m.without_tbn = m.map && state.mistake.map_without_tbn;
    return m;
}

std::vector<std::string> normal_map_errors(const LabState& state, const Mesh& mesh) {
    std::vector<std::string> errors;
    std::string error;
    if (state.normal_map.source != "none" && !find_normal_map(state.normal_map.source, error))
        errors.push_back("normal_map: " + error);
    const bool tangent_space = state.space == Space::Tangent ||
                               (state.compare.what == Compare::Space && state.compare.left.space == Space::Tangent);
    if (!mesh.has_tangent_frame() && (state.normal_map.source != "none" || tangent_space))
        errors.push_back(in_quotes(state.mesh) +
                         ": has no texture coordinates (not every face corner names a vt), and " +
                         (tangent_space ? "space=tangent" : "normal_map=" + state.normal_map.source) +
                         " needs them: accepted are the built-in shapes and OBJ files whose faces are all v/vt or "
                         "v/vt/vn (the mesh loads without normal_map and space=tangent)");
    return errors;
}

}  // namespace shadelab
