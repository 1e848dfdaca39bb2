// The one table of lab parameters. Each entry names a field of LabState, its type, what it
// accepts, its default and its meaning. The --set parser, `shadelab params`, state files, the UI
// panel and lessons all go through this table, so a parameter is declared exactly once.
#pragma once
#include "core/lab_state.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace shadelab {

// Enum: one of a list of words (an enum of LabState); Mesh: a built-in mesh name or an OBJ path;
// NormalMap: a built-in normal map's name or a PNG path (both read through a MeshAccess: text).
enum class ParamType { Enum, Bool, Float, Int, Vec3, Color, Mesh, NormalMap };

struct EnumAccess {
    std::function<int(const LabState&)> get;
    std::function<void(LabState&, int)> set;
};
using BoolAccess = std::function<bool&(LabState&)>;
using FloatAccess = std::function<float&(LabState&)>;
using IntAccess = std::function<int&(LabState&)>;
using Vec3Access = std::function<glm::vec3&(LabState&)>;  // Vec3 and Color
using MeshAccess = std::function<std::string&(LabState&)>;
using ParamAccess = std::variant<EnumAccess, BoolAccess, FloatAccess, IntAccess, Vec3Access, MeshAccess>;

struct Param {
    std::string name;
    ParamType type;
    std::string meaning;             // one line
    std::vector<std::string> words;  // Enum: the accepted words, in enum order
    float min = 0.0f;                // Float, Int, and each component of Vec3/Color
    float max = 0.0f;
    ParamAccess access;

    std::string format(const LabState& state) const;  // the value as text; parse(format(s)) == s
    // Sets the value from text; on failure returns a message saying what is accepted, state untouched.
    std::optional<std::string> parse(LabState& state, std::string_view text) const;
    std::string accepted() const;   // e.g. "one of flat, gouraud, phong"
    std::string type_name() const;  // e.g. "choice", "number", "x,y,z"
};

const std::vector<Param>& params();
const Param* find_param(std::string_view name);
// The names of the table, in table order.
std::vector<std::string> param_names();

// "key=value" -> sets it, or returns one message naming the key and what is accepted.
std::optional<std::string> apply_assignment(LabState& state, std::string_view assignment);

// For a key that the lab once had and has renamed (light.position, ...): what to write instead,
// worded to follow "unknown key 'light.position' (". Nothing for any other name.
std::optional<std::string> renamed_key(std::string_view name);

// Checks the relations no single parameter can (near < far, eye != target, light.selected <= lights, ...).
std::vector<std::string> validate(const LabState& state);

// A state file: "key=value" lines, '#' comments, blank lines. Errors are "FILE:LINE: message".
std::vector<std::string> apply_state_text(LabState& state, std::string_view text, const std::string& file_name);

// All parameters as "key=value" lines, in table order; apply_state_text reads it back exactly.
std::string format_state(const LabState& state);

// A flag's text: format_flag writes "on" or "off"; parse_flag also reads true/false, yes/no,
// 1/0 (nullopt for anything else); flag_accepted() says so.
std::string format_flag(bool value);
std::optional<bool> parse_flag(std::string_view text);
std::string flag_accepted();

// Text helpers shared by the parsers (exact round-trip float formatting).
std::string format_float(float value);
std::optional<float> parse_float(std::string_view text);
std::optional<int> parse_int(std::string_view text);
std::string_view trim(std::string_view text);
std::string comma_list(const std::vector<std::string>& words);  // "a, b, c"

}  // namespace shadelab
