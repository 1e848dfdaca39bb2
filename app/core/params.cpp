// The parameter table and the text form of every value.
#include "core/params.h"

#include "core/compare.h"
#include "core/mesh.h"
#include "core/normal_map.h"
#include "core/message_text.h"
#include "core/overloaded.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace shadelab {

// --- text helpers -------------------------------------------------------------------------------

std::string_view trim(std::string_view text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

std::string format_float(float value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest exact form
    return std::string(buffer, result.ptr);
}

std::optional<float> parse_float(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    float value = 0.0f;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc{} || result.ptr != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<int> parse_int(std::string_view text) {
    text = trim(text);
    int value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc{} || result.ptr != text.data() + text.size()) return std::nullopt;
    return value;
}

std::string format_flag(bool value) { return value ? "on" : "off"; }

std::optional<bool> parse_flag(std::string_view text) {
    text = trim(text);
    for (const char* word : {"on", "true", "yes", "1"})
        if (text == word) return true;
    for (const char* word : {"off", "false", "no", "0"})
        if (text == word) return false;
    return std::nullopt;
}

std::string flag_accepted() { return "on or off (also true/false, yes/no, 1/0)"; }

static std::optional<glm::vec3> parse_vec3(std::string_view text) {
    glm::vec3 v{};
    for (int i = 0; i < 3; ++i) {
        const auto comma = text.find(',');
        if ((i < 2) != (comma != std::string_view::npos)) return std::nullopt;
        const auto value = parse_float(text.substr(0, comma));
        if (!value) return std::nullopt;
        v[i] = *value;
        text = i < 2 ? text.substr(comma + 1) : std::string_view{};
    }
    return v;
}

std::string comma_list(const std::vector<std::string>& words) {
    std::string list;
    for (const auto& word : words) list += (list.empty() ? "" : ", ") + word;
    return list;
}

static std::string format_range(float min, float max) {
    return "[" + format_float(min) + ", " + format_float(max) + "]";
}

// --- Param --------------------------------------------------------------------------------------

std::string Param::format(const LabState& state) const {
    auto& s = const_cast<LabState&>(state);  // accessors are shared by get and set; this only reads
    const Overloaded format_value{
        [&](const EnumAccess& a) { return words.at(static_cast<std::size_t>(a.get(state))); },
        [&](const BoolAccess& a) { return format_flag(a(s)); },
        [&](const FloatAccess& a) { return format_float(a(s)); },
        [&](const IntAccess& a) { return std::to_string(a(s)); },
        [&](const Vec3Access& a) {
            const glm::vec3 v = a(s);
            return format_float(v.x) + "," + format_float(v.y) + "," + format_float(v.z);
        },
        [&](const MeshAccess& a) { return a(s); },
    };
    return std::visit(format_value, access);
}

std::string Param::type_name() const {
    switch (type) {
        case ParamType::Enum: return "choice";
        case ParamType::Bool: return "on/off";
        case ParamType::Float: return "number";
        case ParamType::Int: return "integer";
        case ParamType::Vec3: return "x,y,z";
        case ParamType::Color: return "r,g,b";
        case ParamType::Mesh:
        case ParamType::NormalMap: return "text";
    }
    return "";
}

std::string Param::accepted() const {
    switch (type) {
        case ParamType::Enum: return "one of " + comma_list(words);
        case ParamType::Bool: return flag_accepted();
        case ParamType::Float: return "a number in " + format_range(min, max);
        case ParamType::Int:
            return "an integer in [" + std::to_string(int(min)) + ", " + std::to_string(int(max)) + "]";
        case ParamType::Vec3: return "three numbers x,y,z, each in " + format_range(min, max);
        case ParamType::Color: return "three numbers r,g,b, each in " + format_range(min, max);
        case ParamType::Mesh: return comma_list(builtin_mesh_names()) + " or a path to an .obj file";
        case ParamType::NormalMap: return comma_list(builtin_normal_map_names()) + " or a path to a .png normal map";
    }
    return "";
}

std::optional<std::string> Param::parse(LabState& state, std::string_view text) const {
    text = trim(text);
    const std::string rejected = in_quotes(text) + " is not accepted: expected " + accepted();
    const auto in_range = [&](float v) { return v >= min && v <= max; };
    const Overloaded parse_value{
        [&](const EnumAccess& a) -> std::optional<std::string> {
            for (std::size_t i = 0; i < words.size(); ++i)
                if (words[i] == text) {
                    a.set(state, int(i));
                    return std::nullopt;
                }
            return rejected;
        },
        [&](const BoolAccess& a) -> std::optional<std::string> {
            const auto v = parse_flag(text);
            if (!v) return rejected;
            a(state) = *v;
            return std::nullopt;
        },
        [&](const FloatAccess& a) -> std::optional<std::string> {
            const auto v = parse_float(text);
            if (!v || !in_range(*v)) return rejected;
            a(state) = *v;
            return std::nullopt;
        },
        [&](const IntAccess& a) -> std::optional<std::string> {
            const auto v = parse_int(text);
            if (!v || !in_range(float(*v))) return rejected;
            a(state) = *v;
            return std::nullopt;
        },
        [&](const Vec3Access& a) -> std::optional<std::string> {
            const auto v = parse_vec3(text);
            if (!v || !in_range(v->x) || !in_range(v->y) || !in_range(v->z)) return rejected;
            a(state) = *v;
            return std::nullopt;
        },
        [&](const MeshAccess& a) -> std::optional<std::string> {
            if (text.empty()) return rejected;
            a(state) = std::string(text);
            return std::nullopt;
        },
    };
    return std::visit(parse_value, access);
}

// --- the table ----------------------------------------------------------------------------------

template <class Enum, class Field>
static EnumAccess enum_access(Field field) {
    return EnumAccess{
        [field](const LabState& s) { return int(field(const_cast<LabState&>(s))); },
        [field](LabState& s, int i) { field(s) = Enum(i); },
    };
}

template <class Enum, class Field>
static Param one_of(std::string name, std::string meaning, std::vector<std::string> words, Field field) {
    return Param{std::move(name),         ParamType::Enum, std::move(meaning), std::move(words), 0, 0,
                 enum_access<Enum>(field)};
}

static Param number(std::string name, std::string meaning, float min, float max, FloatAccess field) {
    return Param{std::move(name), ParamType::Float, std::move(meaning), {}, min, max, std::move(field)};
}

static Param flag(std::string name, std::string meaning, BoolAccess field) {
    return Param{std::move(name), ParamType::Bool, std::move(meaning), {}, 0, 1, std::move(field)};
}

static Param vec3(std::string name, std::string meaning, float min, float max, Vec3Access field,
                  ParamType type = ParamType::Vec3) {
    return Param{std::move(name), type, std::move(meaning), {}, min, max, std::move(field)};
}

static Param color(std::string name, std::string meaning, Vec3Access field) {
    return vec3(std::move(name), std::move(meaning), 0.0f, 1.0f, std::move(field), ParamType::Color);
}

// lights, light.selected, then light1.* .. light4.*: one light's keys after the other's.
static std::vector<Param> light_params() {
    using S = LabState;
    std::vector<Param> table{
        Param{"lights",
              ParamType::Int,
              "how many lights shine: light1 .. lightN (their contributions add up)",
              {},
              1,
              float(kMaxLights),
              IntAccess([](S& s) -> int& { return s.light_count; })},
        Param{"light.selected",
              ParamType::Int,
              "the light whose l, r, h the gizmos and the readout show (at most lights)",
              {},
              1,
              float(kMaxLights),
              IntAccess([](S& s) -> int& { return s.selected_light; })},
    };
    for (std::size_t i = 0; i < kMaxLights; ++i) {
        const std::string key = "light" + std::to_string(i + 1);
        table.push_back(one_of<LightType>(
            key + ".type", "point (at the position) or directional (w = 0: infinitely far, towards the position)",
            {"point", "directional"}, [i](S& s) -> LightType& { return s.lights[i].type; }));
        table.push_back(vec3(key + ".position",
                             "the light's position, or for a directional light the direction towards it, in the frame "
                             "it is attached to",
                             -100, 100, [i](S& s) -> glm::vec3& { return s.lights[i].position; }));
        table.push_back(one_of<LightAttach>(
            key + ".attach", "where the light lives: world (street light), object (headlight), camera (flashlight)",
            {"world", "object", "camera"}, [i](S& s) -> LightAttach& { return s.lights[i].attach; }));
        table.push_back(color(key + ".color", "the light's colour Li (linear RGB)",
                              [i](S& s) -> glm::vec3& { return s.lights[i].color; }));
    }
    return table;
}

// compare.left.KEY: the left half's value of KEY, accepted as KEY is (its words, its range).
static Param left_value(const std::vector<Param>& table, const std::string& key, ParamAccess access) {
    Param p = *std::find_if(table.begin(), table.end(), [&](const Param& q) { return q.name == key; });
    p.name = "compare.left." + key;
    p.meaning = "the compare view's left half: " + p.meaning;
    p.access = std::move(access);
    return p;
}

// compare.what, compare.divider, compare.three, then compare.left.* in the order of the parameters they
// stand for.
static std::vector<Param> compare_params(const std::vector<Param>& table) {
    using S = LabState;
    std::vector<std::string> words;
    for (int i = 0; i < kComparisons; ++i) words.push_back(i == 0 ? "off" : compared_key(Compare(i)));
    const auto left = [](S& s) -> CompareSide& { return s.compare.left; };
    return {
        one_of<Compare>("compare.what",
                        "compare view: the left half takes this parameter from compare.left.*, the right half is the "
                        "state as it is (lighting: with both exponents)",
                        std::move(words), [](S& s) -> Compare& { return s.compare.what; }),
        number("compare.divider",
               "where the compare view's halves meet, 0 = left edge, 1 = right edge of the camera's picture", 0, 1,
               [](S& s) -> float& { return s.compare.divider; }),
        flag("compare.three",
             "with compare.what = shading: three bands, flat, Gouraud and Phong from the left, at the thirds "
             "(shading, compare.left.shading and compare.divider are then not used)",
             [](S& s) -> bool& { return s.compare.three; }),
        left_value(table, "shading", enum_access<Shading>([left](S& s) -> Shading& { return left(s).shading; })),
        left_value(table, "lighting", enum_access<Lighting>([left](S& s) -> Lighting& { return left(s).lighting; })),
        left_value(table, "exponent", FloatAccess([left](S& s) -> float& { return left(s).exponent; })),
        left_value(table, "blinn_exponent", FloatAccess([left](S& s) -> float& { return left(s).blinn_exponent; })),
        left_value(table, "viewer", enum_access<Viewer>([left](S& s) -> Viewer& { return left(s).viewer; })),
        left_value(table, "space", enum_access<Space>([left](S& s) -> Space& { return left(s).space; })),
        left_value(table, "normal_transform",
                   enum_access<NormalTransform>([left](S& s) -> NormalTransform& { return left(s).normal_transform; })),
        left_value(table, "material.ka", FloatAccess([left](S& s) -> float& { return left(s).ka; })),
        left_value(table, "material.kd", FloatAccess([left](S& s) -> float& { return left(s).kd; })),
        left_value(table, "material.ks", FloatAccess([left](S& s) -> float& { return left(s).ks; })),
    };
}

static std::vector<Param> make_params() {
    using S = LabState;
    std::vector<Param> table{
        one_of<Shading>("shading", "where lighting is evaluated: once per triangle, per vertex, or per pixel",
                        {"flat", "gouraud", "phong"}, [](S& s) -> Shading& { return s.shading; }),
        one_of<Lighting>("lighting", "specular model: Phong (r·v)^α or Blinn-Phong (n·h)^α′", {"phong", "blinn-phong"},
                         [](S& s) -> Lighting& { return s.lighting; }),
        number("exponent", "Phong shininess α in (r·v)^α", 1, 2048, [](S& s) -> float& { return s.exponent; }),
        number("blinn_exponent", "Blinn-Phong shininess α′ in (n·h)^α′ (about 4α matches Phong)", 1, 8192,
               [](S& s) -> float& { return s.blinn_exponent; }),
        flag("blinn_match", "keep α′ = 4α, so Blinn-Phong's highlight matches Phong's size",
             [](S& s) -> bool& { return s.blinn_match; }),
        one_of<Viewer>("viewer", "infinite: one v = −look for the frame; local: v = (e − p)/‖e − p‖",
                       {"infinite", "local"}, [](S& s) -> Viewer& { return s.viewer; }),
        one_of<Space>("space", "coordinate system the lighting is computed in",
                      {"object", "world", "eye", "clip", "tangent"}, [](S& s) -> Space& { return s.space; }),
        one_of<NormalTransform>(
            "normal_transform",
            "how normals are transformed: inverse-transpose (correct), model (the classic bug), cofactor",
            {"inverse-transpose", "model", "cofactor"}, [](S& s) -> NormalTransform& { return s.normal_transform; }),
        vec3("scale", "model scale S along x,y,z (zero and negative allowed)", -10, 10,
             [](S& s) -> glm::vec3& { return s.scale; }),
        vec3("rotate", "model rotation R in degrees about x, then y, then z", -360, 360,
             [](S& s) -> glm::vec3& { return s.rotate; }),
        vec3("translate", "model translation T (M = T·R·S)", -10, 10, [](S& s) -> glm::vec3& { return s.translate; }),
        Param{"mesh",
              ParamType::Mesh,
              "the surface: a built-in shape or an .obj file",
              {},
              0,
              0,
              MeshAccess([](S& s) -> std::string& { return s.mesh; })},
        Param{"tessellation",
              ParamType::Int,
              "how finely built-in shapes are divided",
              {},
              3,
              512,
              IntAccess([](S& s) -> int& { return s.tessellation; })},
    };
    for (Param& p : light_params()) table.push_back(std::move(p));
    std::vector<Param> rest{
        color("material.color", "material colour C (linear RGB)", [](S& s) -> glm::vec3& { return s.material.color; }),
        number("material.ka", "ambient coefficient ka", 0, 1, [](S& s) -> float& { return s.material.ka; }),
        number("material.kd", "diffuse coefficient kd", 0, 1, [](S& s) -> float& { return s.material.kd; }),
        number("material.ks", "specular coefficient ks", 0, 1, [](S& s) -> float& { return s.material.ks; }),
        Param{"normal_map",
              ParamType::NormalMap,
              "per-pixel normals from a map in the tangent frame T, B, N (Phong shading; the mesh needs uv)",
              {},
              0,
              0,
              MeshAccess([](S& s) -> std::string& { return s.normal_map.source; })},
        number("normal_map.strength", "how far the map tilts the normal: 0 none, 1 as the map has it", 0, 4,
               [](S& s) -> float& { return s.normal_map.strength; }),
        number("normal_map.tiling", "how many times the map repeats across the texture's unit square (u and v)", 0.25f,
               64, [](S& s) -> float& { return s.normal_map.tiling; }),
        vec3("camera.eye", "camera position e in world coordinates", -100, 100,
             [](S& s) -> glm::vec3& { return s.camera.eye; }),
        vec3("camera.target", "point the camera looks at", -100, 100,
             [](S& s) -> glm::vec3& { return s.camera.target; }),
        vec3("camera.up", "camera up direction", -1, 1, [](S& s) -> glm::vec3& { return s.camera.up; }),
        number("camera.fov", "field of view in degrees, across the shorter side of the view", 5, 170,
               [](S& s) -> float& { return s.camera.fov; }),
        number("camera.near", "near clipping distance", 0.001f, 100, [](S& s) -> float& { return s.camera.near; }),
        number("camera.far", "far clipping distance", 0.01f, 10000, [](S& s) -> float& { return s.camera.far; }),
        color("background", "background colour (linear RGB)", [](S& s) -> glm::vec3& { return s.background; }),
        flag("pick.active", "whether a point is picked", [](S& s) -> bool& { return s.pick.active; }),
        vec3("pick.position", "the picked point in object coordinates (glued to the surface)", -1000, 1000,
             [](S& s) -> glm::vec3& { return s.pick.position; }),
        flag("show.gizmos", "draw n, l, v, r, h as labelled arrows at the pick",
             [](S& s) -> bool& { return s.show.gizmos; }),
        flag("show.tangent_frame",
             "with the arrows, the tangent frame T, B, N at the pick: T the way the texture's u grows, B the way v "
             "grows",
             [](S& s) -> bool& { return s.show.tangent_frame; }),
        flag("show.normals", "normal hedgehog: the normals in use (and the correct ones where they differ)",
             [](S& s) -> bool& { return s.show.normals; }),
        flag("show.view_vectors", "hedgehog of v: parallel for the infinite viewer, converging for the local one",
             [](S& s) -> bool& { return s.show.view_vectors; }),
        flag("show.heatmap", "colour each pixel by the angle between the normal in use and the correct one",
             [](S& s) -> bool& { return s.show.heatmap; }),
        flag("show.observer",
             "watch from the side: the lighting still uses camera.eye, drawn as a marker (see the v hedgehog converge)",
             [](S& s) -> bool& { return s.show.observer; }),
        flag("show.lobe_plot", "plot the specular factor against angle for Phong and Blinn-Phong",
             [](S& s) -> bool& { return s.show.lobe_plot; }),
        flag("show.code",
             "the code pane with the panels: the GLSL that runs, its lighting term by term, the C++ normal matrix",
             [](S& s) -> bool& { return s.show.code; }),
        flag("mistake.unnormalized_halfway", "classic mistake: h = ½(l + v), not normalised",
             [](S& s) -> bool& { return s.mistake.unnormalized_halfway; }),
        flag("mistake.no_renormalize",
             "classic mistake: the normal is never renormalised (not after the normal matrix, not per pixel)",
             [](S& s) -> bool& { return s.mistake.no_renormalize; }),
        flag("mistake.map_without_tbn",
             "classic mistake: the normal map's normal is used as if it were already in the lighting space (no TBN)",
             [](S& s) -> bool& { return s.mistake.map_without_tbn; }),
    };
    for (Param& p : rest) table.push_back(std::move(p));
    for (Param& p : compare_params(table)) table.push_back(std::move(p));
    return table;
}

const std::vector<Param>& params() {
    static const std::vector<Param> table = make_params();
    return table;
}

const Param* find_param(std::string_view name) {
    for (const auto& p : params())
        if (p.name == name) return &p;
    return nullptr;
}

std::vector<std::string> param_names() {
    std::vector<std::string> names;
    for (const Param& p : params()) names.push_back(p.name);
    return names;
}

std::optional<std::string> renamed_key(std::string_view name) {
    if (name == "show.split")
        return "the split view is one case of the compare view now: compare.what=normal_transform, with M⁻ᵀ on the "
               "left (compare.left.normal_transform) and normal_transform on the right";
    if (name == "show.split_position") return "it is compare.divider now";
    if (name == "compare")
        return "the compare view's keys all start with compare.: compare.what picks what the halves differ in";
    for (const char* field : {"position", "attach", "color"})
        if (name == std::string("light.") + field)
            return "the lights are numbered since there can be " + std::to_string(kMaxLights) + ": it is light1." +
                   field + " now, and light2 .. light" + std::to_string(kMaxLights) + " are the others";
    return std::nullopt;
}

// --- assignments and state files ----------------------------------------------------------------

std::optional<std::string> apply_assignment(LabState& state, std::string_view assignment) {
    const auto equals = assignment.find('=');
    if (equals == std::string_view::npos)
        return in_quotes(assignment) + " is not KEY=VALUE (see `shadelab params` for the keys)";
    const std::string key(trim(assignment.substr(0, equals)));
    const Param* param = find_param(key);
    if (!param) {
        if (const auto renamed = renamed_key(key)) return "unknown key " + in_quotes(key) + " (" + *renamed + ")";
        return "unknown key " + in_quotes(key) + " (see `shadelab params` for the accepted keys)";
    }
    if (auto error = param->parse(state, assignment.substr(equals + 1))) return key + ": " + *error;
    return std::nullopt;
}

std::vector<std::string> validate(const LabState& state) {
    std::vector<std::string> errors;
    const Camera& c = state.camera;
    if (!(c.near < c.far))
        errors.push_back("camera.near (" + format_float(c.near) + ") must be less than camera.far (" +
                         format_float(c.far) + ")");
    if (state.selected_light > state.light_count)
        errors.push_back("light.selected (" + std::to_string(state.selected_light) + ") must be at most lights (" +
                         std::to_string(state.light_count) + ")");
    const glm::vec3 look = c.target - c.eye;
    if (glm::length(look) < 1e-6f) errors.push_back("camera.eye and camera.target must differ");
    else if (glm::length(glm::cross(glm::normalize(look), c.up)) < 1e-4f)
        errors.push_back("camera.up must not be zero or parallel to the view direction (camera.target - camera.eye)");
    // Off keeps it for D, which turns the last comparison back on.
    if (state.compare.three && state.compare.what != Compare::Shading && state.compare.what != Compare::Off)
        errors.push_back("compare.three=on needs compare.what=shading (it is " + compared_key(state.compare.what) +
                         "): only the shading is compared in three bands");
    return errors;
}

std::vector<std::string> apply_state_text(LabState& state, std::string_view text, const std::string& file_name) {
    std::vector<std::string> errors;
    int line_number = 0;
    std::istringstream lines{std::string(text)};
    for (std::string line; std::getline(lines, line);) {
        ++line_number;
        const auto content = trim(std::string_view(line).substr(0, line.find('#')));
        if (content.empty()) continue;
        if (auto error = apply_assignment(state, content))
            errors.push_back(file_name + ":" + std::to_string(line_number) + ": " + *error);
    }
    return errors;
}

std::string format_state(const LabState& state) {
    std::string text;
    for (const auto& p : params()) text += p.name + "=" + p.format(state) + "\n";
    return text;
}

}  // namespace shadelab
