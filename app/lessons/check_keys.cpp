#include "lessons/check_keys.h"

namespace shadelab {

const std::vector<ReadoutKey>& readout_keys() {
    using R = const Readout&;
    static const std::vector<ReadoutKey> keys{
        {"readout.hit", "whether the picked point is on the surface", ReadoutFlag([](R r) { return r.hit; })},
        {"readout.n_dot_l", "n.l at the picked point, for the selected light",
         ReadoutNumber([](R r) { return r.selected_light().terms.n_dot_l; }), -1.0f, 1.0f},
        {"readout.r_dot_v", "r.v at the picked point, for the selected light",
         ReadoutNumber([](R r) { return r.selected_light().terms.r_dot_v; }), -1.0f, 1.0f},
        {"readout.n_dot_h", "n.h at the picked point, for the selected light",
         ReadoutNumber([](R r) { return r.selected_light().terms.n_dot_h; }), -1.0f, 1.0f},
        {"readout.specular_factor", "the specular factor S at the picked point, for the selected light",
         ReadoutNumber([](R r) { return r.selected_light().terms.specular_factor; }), 0.0f, 1.0f},
        {"readout.faces_away_from_light", "n.l <= 0 at the picked point for the selected light (only its ambient term)",
         ReadoutFlag([](R r) { return r.faces_away_from_light; })},
        {"readout.faces_away_from_viewer", "n.v <= 0 at the picked point",
         ReadoutFlag([](R r) { return r.faces_away_from_viewer; })},
    };
    return keys;
}

std::string check_keys_accepted() {
    std::vector<std::string> names;
    for (const ReadoutKey& k : readout_keys()) names.push_back(k.name);
    return "a parameter name (see `shadelab params`) or one of " + comma_list(names);
}

std::vector<std::string> check_key_names() {
    std::vector<std::string> names = param_names();
    for (const ReadoutKey& k : readout_keys()) names.push_back(k.name);
    return names;
}

std::optional<CheckKey> CheckKey::find(std::string_view name) {
    if (const Param* param = find_param(name)) return CheckKey(param);
    for (const ReadoutKey& k : readout_keys())
        if (k.name == name) return CheckKey(&k);
    return std::nullopt;
}

const std::string& CheckKey::name() const { return param_ ? param_->name : readout_->name; }

bool CheckKey::is_number() const {
    if (param_) return param_->type == ParamType::Float || param_->type == ParamType::Int;
    return std::holds_alternative<ReadoutNumber>(readout_->get);
}

bool CheckKey::allows_equals() const {
    if (param_) return param_->type != ParamType::Float;
    return !is_number();
}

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

bool CheckKey::undefined(const Readout& readout) const {
    return readout_ && readout_->name != "readout.hit" && !readout.hit;
}

std::optional<std::string> CheckKey::current_text(const LabState& state, const Readout& readout) const {
    if (param_) return param_->format(state);
    if (undefined(readout)) return std::nullopt;
    if (const auto* number = std::get_if<ReadoutNumber>(&readout_->get)) return format_float((*number)(readout));
    return format_flag(std::get<ReadoutFlag>(readout_->get)(readout));
}

std::optional<float> CheckKey::current_number(const LabState& state, const Readout& readout) const {
    if (param_) return parse_float(param_->format(state));
    if (undefined(readout)) return std::nullopt;
    return std::get<ReadoutNumber>(readout_->get)(readout);
}

}  // namespace shadelab
