#include "lessons/check_keys.h"

#include "core/lighting.h"
#include "core/space_costs.h"
#include "lessons/suggest.h"

#include <limits>

namespace shadelab {

namespace {

using R = const Readout&;

// No bound: with the no-renormalise mistake n is as long as the normal matrix makes it, and so
// are n·l, r·v, n·h, r, S and the unclamped terms; positions have no bound either.
constexpr float kUnbounded = std::numeric_limits<float>::max();

ReadoutKey number(std::string name, std::string meaning, ReadoutNumber get, float min, float max,
                  std::string undefined_when = {}, bool needs_gpu = false) {
    return ReadoutKey{std::move(name),           std::move(meaning), std::move(get), min, max,
                      std::move(undefined_when), needs_gpu};
}

ReadoutKey state_number(std::string name, std::string meaning, StateNumber get) {
    return ReadoutKey{std::move(name), std::move(meaning), std::move(get), 0.0f, kUnbounded, {}, false};
}

// Every readout value but readout.hit and the state's own numbers describes the picked point.
bool needs_pick(const ReadoutKey& k) { return k.name != "readout.hit" && !std::holds_alternative<StateNumber>(k.get); }

ReadoutKey flag(std::string name, std::string meaning, ReadoutFlag get) {
    return ReadoutKey{std::move(name), std::move(meaning), std::move(get), 0.0f, 0.0f, {}, false};
}

// One key per component: "readout.n_x", "readout.n_y", "readout.n_z" (or _r, _g, _b for colours).
void add_components(std::vector<ReadoutKey>& keys, const std::string& name, const std::string& meaning,
                    const std::function<std::optional<glm::vec3>(R)>& get, bool colour, float bound,
                    const std::string& undefined_when = {}, bool needs_gpu = false) {
    const char* const suffixes = colour ? "rgb" : "xyz";
    for (int i = 0; i < 3; ++i) {
        const std::string suffix(1, suffixes[i]);
        keys.push_back(number(
            "readout." + name + "_" + suffix, meaning + ", " + suffix,
            [get, i](R r) -> std::optional<float> {
                const auto v = get(r);
                return v ? std::optional<float>((*v)[i]) : std::nullopt;
            },
            colour ? 0.0f : -bound, bound, undefined_when, needs_gpu));
    }
}

std::vector<ReadoutKey> make_readout_keys() {
    std::vector<ReadoutKey> keys{
        flag("readout.hit", "whether the picked point is on the surface", [](R r) { return r.hit; }),
        number(
            "readout.n_dot_l", "n·l at the picked point, for the selected light",
            [](R r) { return r.selected_light().terms.n_dot_l; }, -kUnbounded, kUnbounded),
        number(
            "readout.r_dot_v", "r·v at the picked point, for the selected light",
            [](R r) { return r.selected_light().terms.r_dot_v; }, -kUnbounded, kUnbounded),
        number(
            "readout.n_dot_h", "n·h at the picked point, for the selected light",
            [](R r) { return r.selected_light().terms.n_dot_h; }, -kUnbounded, kUnbounded),
        number(
            "readout.specular_factor", "the specular factor S at the picked point, for the selected light",
            [](R r) { return r.selected_light().terms.specular_factor; }, 0.0f, kUnbounded),
        number(
            "readout.phong_factor", "Phong's S there, max(0, r·v)^α, whichever model is in use",
            [](R r) { return r.phong_factor; }, 0.0f, kUnbounded),
        number(
            "readout.blinn_factor", "Blinn-Phong's S there, max(0, n·h)^α′, whichever model is in use",
            [](R r) { return r.blinn_factor; }, 0.0f, kUnbounded),
        flag("readout.faces_away_from_light",
             "n·l <= 0 at the picked point for the selected light (only its ambient term)",
             [](R r) { return r.faces_away_from_light; }),
        flag("readout.faces_away_from_viewer", "n·v <= 0 at the picked point",
             [](R r) { return r.faces_away_from_viewer; }),
    };
    const struct {
        const char* name;
        const char* meaning;
        glm::vec3 (*a)(R);
        glm::vec3 (*b)(R);
    } angles[] = {
        {"angle_n_l", "∠(n, l) in degrees", [](R r) { return r.sample.n; }, [](R r) { return r.selected_light().l; }},
        {"angle_r_v", "∠(r, v) in degrees", [](R r) { return r.selected_light().terms.r; },
         [](R r) { return r.sample.v; }},
        {"angle_n_h", "∠(n, h) in degrees", [](R r) { return r.sample.n; },
         [](R r) { return r.selected_light().terms.h; }},
        {"angle_l_v", "∠(l, v) in degrees", [](R r) { return r.selected_light().l; }, [](R r) { return r.sample.v; }},
    };
    for (const auto& a : angles)
        keys.push_back(number(
            std::string("readout.") + a.name, a.meaning, [a](R r) { return angle_degrees(a.a(r), a.b(r)); }, 0.0f,
            180.0f, "one of the two vectors is zero"));

    const struct {
        const char* name;
        glm::vec3 (*get)(R);
        float bound;
    } vectors[] = {{"n", [](R r) { return r.sample.n; }, kUnbounded},
                   {"l", [](R r) { return r.selected_light().l; }, 1.0f},
                   {"v", [](R r) { return r.sample.v; }, 1.0f},
                   {"r", [](R r) { return r.selected_light().terms.r; }, kUnbounded},
                   {"h", [](R r) { return r.selected_light().terms.h; }, 1.0f}};
    for (const auto& v : vectors)
        add_components(
            keys, v.name, std::string(v.name) + " in the lighting space",
            [get = v.get](R r) { return std::optional<glm::vec3>(get(r)); }, false, v.bound);

    keys.push_back(number(
        "readout.n_length", "|n| as used (below 1 or above it only with the no-renormalise mistake)",
        [](R r) { return glm::length(r.sample.n); }, 0.0f, kUnbounded));
    keys.push_back(number(
        "readout.h_length", "|h| as used (below 1 only with the unnormalised-h mistake)",
        [](R r) { return glm::length(r.selected_light().terms.h); }, 0.0f, 1.0f));
    keys.push_back(number(
        "readout.l_plus_v_length", "‖l + v‖ before normalising, 2 cos(½∠(l, v))",
        [](R r) { return glm::length(r.selected_light().l + r.sample.v); }, 0.0f, 2.0f));

    add_components(
        keys, "p", "the picked point's position in the lighting space",
        [](R r) { return std::optional<glm::vec3>(r.sample.position); }, false, kUnbounded);
    add_components(
        keys, "light", "the selected light's position (a directional light: its direction) in the lighting space",
        [](R r) { return std::optional<glm::vec3>(r.light_position); }, false, kUnbounded);
    keys.push_back(number(
        "readout.light_clip_w",
        "the selected light's w in clip space (−z in eye space; ≤ 0 on or behind the eye plane)",
        [](R r) { return r.light_clip_w; }, -kUnbounded, kUnbounded));
    add_components(
        keys, "eye", "the eye's position in the lighting space", [](R r) { return r.eye; }, false, kUnbounded,
        "the eye is at infinity in clip space");

    add_components(
        keys, "diffuse", "the diffuse term kd·max(0, n·l)·C·Lc (before clamping)",
        [](R r) { return std::optional<glm::vec3>(r.selected_light().terms.diffuse); }, true, kUnbounded);
    add_components(
        keys, "specular", "the specular term [n·l > 0]·ks·S·Lc (before clamping)",
        [](R r) { return std::optional<glm::vec3>(r.selected_light().terms.specular); }, true, kUnbounded);
    add_components(
        keys, "color", "the colour the CPU reference draws there (Gouraud: interpolated from the vertices)",
        [](R r) { return std::optional<glm::vec3>(r.sample.color); }, true, 1.0f);
    add_components(
        keys, "pixel", "the pixel the GPU drew there, before the overlays", [](R r) { return r.gpu_pixel; }, true, 1.0f,
        "no GPU pixel: nothing was drawn with GL, or the pick is outside the view", true);

    keys.push_back(number(
        "readout.normal_error", "degrees between the normal in use and the correct one by M⁻ᵀ (the heatmap's angle)",
        [](R r) { return r.normal_error; }, 0.0f, 180.0f, "the normal there is zero"));
    keys.push_back(state_number("readout.products_per_vertex",
                                "matrix-vector products per vertex for the state's space (the cost table's total)",
                                [](const LabState& s) { return float(space_cost(s).vertex_total()); }));
    keys.push_back(state_number("readout.products_per_frame",
                                "matrix-vector products per frame for the state's space, lights and viewer",
                                [](const LabState& s) { return float(space_cost(s).frame_total()); }));
    return keys;
}

// The words of readout.WORD.KEY: the halves (the first and the last band of any compare view),
// then the three shading bands (only with compare.three).
constexpr const char* kBandWords[] = {"left", "right", "flat", "gouraud", "phong"};
constexpr int kHalfWords = 2;

// "readout.n_dot_l" -> "readout.left.n_dot_l".
std::string band_key_name(std::string_view word, const std::string& readout_key) {
    const std::string_view rest = std::string_view(readout_key).substr(std::string_view("readout.").size());
    return "readout." + std::string(word) + "." + std::string(rest);
}

const ReadoutKey* find_readout_key(std::string_view name) {
    for (const ReadoutKey& k : readout_keys())
        if (k.name == name) return &k;
    return nullptr;
}

// "readout.WORD.KEY" split into WORD and "readout.KEY", or nullopt for a name without a middle part.
std::optional<std::pair<std::string_view, std::string>> split_band_word(std::string_view name) {
    constexpr std::string_view prefix = "readout.";
    if (name.substr(0, prefix.size()) != prefix) return std::nullopt;
    const std::string_view rest = name.substr(prefix.size());
    const std::size_t dot = rest.find('.');
    if (dot == std::string_view::npos) return std::nullopt;
    return std::pair{rest.substr(0, dot), std::string(prefix) + std::string(rest.substr(dot + 1))};
}

}  // namespace

const Readout& PickReadouts::of(int band) const {
    static const Readout nothing;
    if (band == pick_band) return pick;
    return band >= 0 && band < int(bands.size()) ? bands[std::size_t(band)] : nothing;
}

const std::vector<ReadoutKey>& readout_keys() {
    static const std::vector<ReadoutKey> keys = make_readout_keys();
    return keys;
}

std::string check_keys_accepted() {
    return "a parameter name (see `shadelab params`) or a readout key (lessons/FORMAT.md): readout.hit, "
           "readout.n_dot_l, readout.angle_r_v, readout.n_x, readout.light_clip_w, readout.pixel_r, ..., and in the "
           "compare view each half's: readout.left.n_dot_l, readout.right.n_dot_l, ..., and with the three shading "
           "bands "
           "each band's: readout.flat.n_dot_l, readout.gouraud.n_dot_l, readout.phong.n_dot_l, ...";
}

std::vector<std::string> check_key_names() {
    std::vector<std::string> names = param_names();
    for (const ReadoutKey& k : readout_keys()) names.push_back(k.name);
    for (const char* word : kBandWords)
        for (const ReadoutKey& k : readout_keys()) names.push_back(band_key_name(word, k.name));
    return names;
}

std::string check_key_suggestion(std::string_view name) {
    std::string suggestion = key_suggestion(name, check_key_names());
    const auto split = split_band_word(name);
    if (suggestion.empty() && split && find_readout_key(split->second)) {
        suggestion = "there is no half or band '" + std::string(split->first) + "': ";
        for (int word = 0; word < int(std::size(kBandWords)); ++word)
            suggestion += std::string(word == 0                                ? ""
                                      : word + 1 == int(std::size(kBandWords)) ? " or "
                                                                               : ", ") +
                          band_key_name(kBandWords[word], split->second);
        suggestion += "? ";
    }
    return suggestion;
}

std::optional<CheckKey> CheckKey::find(std::string_view name) {
    if (const Param* param = find_param(name)) return CheckKey(param);
    if (const ReadoutKey* k = find_readout_key(name)) return CheckKey(k, k->name, std::nullopt);
    if (const auto split = split_band_word(name))
        for (int word = 0; word < int(std::size(kBandWords)); ++word)
            if (split->first == kBandWords[word])
                if (const ReadoutKey* k = find_readout_key(split->second)) return CheckKey(k, std::string(name), word);
    return std::nullopt;
}

const std::string& CheckKey::name() const { return name_; }

bool CheckKey::is_number() const {
    if (param_) return param_->type == ParamType::Float || param_->type == ParamType::Int;
    return !std::holds_alternative<ReadoutFlag>(readout_->get);
}

bool CheckKey::allows_equals() const {
    if (param_) return param_->type != ParamType::Float;
    return !is_number();
}

bool CheckKey::needs_gpu() const { return readout_ && readout_->needs_gpu; }

float CheckKey::min() const { return param_ ? param_->min : readout_->min; }
float CheckKey::max() const { return param_ ? param_->max : readout_->max; }

std::optional<std::string> CheckKey::text_form(std::string_view text) const {
    if (param_) {
        LabState scratch;
        if (param_->parse(scratch, text)) return std::nullopt;
        return param_->format(scratch);
    }
    const auto flag = parse_flag(text);
    if (!flag) return std::nullopt;
    return format_flag(*flag);
}

std::string CheckKey::accepted() const {
    if (param_) return param_->accepted();
    return is_number() ? "a number" : flag_accepted();
}

std::optional<int> CheckKey::band(const LabState& state) const {
    const int count = band_count(state);
    if (!band_word_) return std::nullopt;
    if (*band_word_ < kHalfWords) {
        if (count == 1) return std::nullopt;
        return band_of_half(state, *band_word_ == 0 ? Half::Left : Half::Right);
    }
    if (count != 3) return std::nullopt;
    return *band_word_ - kHalfWords;
}

const Readout& CheckKey::source(const LabState& state, const PickReadouts& readouts) const {
    return band_word_ ? readouts.of(*band(state)) : readouts.pick;
}

bool CheckKey::defined(const LabState& state, const PickReadouts& readouts) const {
    if (band_word_ && !band(state)) return false;
    return !needs_pick(*readout_) || source(state, readouts).hit;
}

std::string CheckKey::undefined_reason(const LabState& state, const PickReadouts& readouts) const {
    if (!readout_) return "";
    if (band_word_ && !band(state)) {
        const std::string word = kBandWords[*band_word_];
        if (*band_word_ < kHalfWords) return "the compare view is off, so there is no " + word + " half";
        return "the compare view does not show the shading in three bands (compare.three), so there is no " + word +
               " band";
    }
    if (!defined(state, readouts)) return "nothing picked";
    if (band_word_ && readout_->needs_gpu && *band(state) != readouts.pick_band)
        return band_count(state) == 2 ? "the pick is in the other half, so no GPU pixel was drawn there in this one"
                                      : "the pick is in another band, so no GPU pixel was drawn there in this one";
    return readout_->undefined_when;
}

std::optional<std::string> CheckKey::current_text(const LabState& state, const PickReadouts& readouts) const {
    if (param_) return param_->format(state);
    if (!defined(state, readouts)) return std::nullopt;
    if (const auto* number = std::get_if<ReadoutNumber>(&readout_->get)) {
        const auto value = (*number)(source(state, readouts));
        return value ? std::optional(format_float(*value)) : std::nullopt;
    }
    if (std::holds_alternative<StateNumber>(readout_->get)) return format_float(*current_number(state, readouts));
    return format_flag(std::get<ReadoutFlag>(readout_->get)(source(state, readouts)));
}

std::optional<float> CheckKey::current_number(const LabState& state, const PickReadouts& readouts) const {
    if (param_) return parse_float(param_->format(state));
    if (!defined(state, readouts)) return std::nullopt;
    if (const auto* number = std::get_if<StateNumber>(&readout_->get))
        return (*number)(band_word_ ? band_state(state, *band(state)) : state);
    return std::get<ReadoutNumber>(readout_->get)(source(state, readouts));
}

}  // namespace shadelab
