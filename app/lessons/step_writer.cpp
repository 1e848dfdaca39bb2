#include "lessons/step_writer.h"

#include "core/mesh.h"
#include "core/params.h"

#include <cstdio>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

// The value as TOML: on/off as a boolean, numbers as numbers, everything else as the text form
// that --set reads (choices, vectors, colours, the mesh).
std::string toml_value(const Param& p, const LabState& state) {
    const std::string text = p.format(state);
    switch (p.type) {
        case ParamType::Bool: return parse_flag(text).value_or(false) ? "true" : "false";
        case ParamType::Float:
        case ParamType::Int: return text;
        default: return toml_string(text);
    }
}

// `key = ["a", "b"]`, or nothing for an empty list.
std::string toml_list(const std::string& key, const std::vector<std::string>& values) {
    if (values.empty()) return {};
    std::string toml = key + " = [";
    for (std::size_t i = 0; i < values.size(); ++i) toml += (i ? ", " : "") + toml_string(values[i]);
    return toml + "]\n";
}

// A picked point is the step's `pick`, not two state keys.
bool is_pick_key(const LabState& state, const std::string& name) {
    return state.pick.active && (name == "pick.active" || name == "pick.position");
}

// An OBJ file inside the lesson's folder, relative to it; any other mesh as it is.
LabState with_lesson_mesh(LabState state, const std::optional<fs::path>& lesson_file) {
    if (!lesson_file || is_builtin_mesh(state.mesh)) return state;
    std::error_code error;
    const fs::path folder = fs::weakly_canonical(fs::absolute(*lesson_file, error).parent_path(), error);
    const fs::path mesh = fs::weakly_canonical(fs::absolute(state.mesh, error), error);
    if (error) return state;
    const fs::path relative = mesh.lexically_relative(folder);
    if (!relative.empty() && *relative.begin() != "..") state.mesh = relative.generic_string();
    return state;
}

}  // namespace

std::string toml_string(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (byte < 0x20 || byte == 0x7f) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04x", unsigned(byte));
            out += escape;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string lesson_step_toml(const LabState& lab_state, const std::vector<std::string>& highlight,
                             const std::vector<std::string>& code_highlight,
                             const std::optional<fs::path>& lesson_file) {
    const LabState state = with_lesson_mesh(lab_state, lesson_file);
    std::string toml =
        "[[step]]\ntitle = \"A view from the lab\"\ntext = \"\"\"\nWhat the student should see here.\n\"\"\"\n";
    toml += toml_list("highlight", highlight) + toml_list("code.highlight", code_highlight);
    if (state.pick.active) {
        const glm::vec3 p = state.pick.position;
        toml += "pick = [" + format_float(p.x) + ", " + format_float(p.y) + ", " + format_float(p.z) + "]\n";
    }
    const LabState defaults;
    std::string keys;
    for (const Param& p : params())
        if (!is_pick_key(state, p.name) && p.format(state) != p.format(defaults))
            keys += p.name + " = " + toml_value(p, state) + "\n";
    if (!keys.empty()) toml += "\n[step.state]\n" + keys;
    return toml;
}

std::string new_lesson_toml(const std::string& title) {
    return "# A ShadeLab lesson: lessons/FORMAT.md describes the format, `shadelab check-lesson` checks it.\n"
           "# Add steps from the window: the Files group's \"Append this view to the lesson\".\n"
           "title = " +
           toml_string(title) + "\nsummary = \"What this lesson is about.\"\n\n" + lesson_step_toml(LabState{}, {});
}

}  // namespace shadelab
