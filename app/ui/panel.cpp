// The side panel, top to bottom: warnings; the readout at the pick (readout_view), pinned at the
// top unless the student unpins it; then, scrolling: shading and lighting with the lobe plot
// (lobe_plot); viewer and space, with the formulas and the cost of the chosen space; the model
// (scale with a uniform lock, rotation, translation); the normal transform (matrix_view); light
// and material; mesh; camera; overlays, whose heatmap colour bar and split divider are drawn over
// the 3D view (heatmap_legend); the classic mistakes; the view (theme, antialiasing). Labels that
// do not fit the panel's width go on their own line (fitted_widgets).
#include "ui/panel.h"

#include "core/compare.h"
#include "core/lighting.h"
#include "core/mesh.h"
#include "core/normal_map.h"
#include "core/space_costs.h"
#include "core/spaces.h"
#include "core/transforms.h"
#include "ui/animation_export.h"
#include "ui/code_pane.h"
#include "ui/file_group.h"
#include "ui/fitted_widgets.h"
#include "ui/lobe_plot.h"
#include "ui/matrix_view.h"
#include "ui/param_widgets.h"
#include "ui/picture_export.h"
#include "ui/readout_view.h"
#include "ui/text_style.h"
#include "ui/theme.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <filesystem>
#include <initializer_list>
#include <variant>

namespace shadelab {

namespace {

// |sx| = |sy| = |sz|: then M = TRS is a similarity and preserves angles.
bool is_uniform(glm::vec3 scale) {
    const glm::vec3 a = glm::abs(scale);
    const float largest = std::max({a.x, a.y, a.z});
    return largest - std::min({a.x, a.y, a.z}) <= 1e-4f * largest;
}

// "M^-T" (the notation of core's cost items) as it is printed: "M⁻ᵀ".
std::string pretty(std::string text) {
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"^-T", "⁻ᵀ"}, {"^-1", "⁻¹"}})
        for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
    return text;
}

// A core message as the panel prints it: maths notation, a capital letter, a full stop.
std::string sentence(const std::string& message) {
    std::string text = pretty(message);
    if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = char(text[0] - 'a' + 'A');
    if (!text.empty() && text.back() != '.') text += '.';
    return text;
}

const Light& selected_light(const LabState& s) { return s.lights[std::size_t(selected_light_index(s))]; }

bool only_directional_lights(const LabState& s) {
    for (int i = 0; i < s.light_count; ++i)
        if (s.lights[std::size_t(i)].type != LightType::Directional) return false;
    return true;
}

// --- Shading and lighting -----------------------------------------------------------------------

void shading_group(LabState& s, PanelState& panel, const FrameInfo& info) {
    param_widget(s, panel, "shading", "Shading");
    if (band_count(s) == 3)
        note_text("The compare view shows all three side by side; this choice shows once it is off (D).");
    param_widget(s, panel, "lighting", "Lighting");
    param_widget(s, panel, "exponent", "α (Phong)");
    param_widget(s, panel, "blinn_match", "match Phong: α′ = 4α");
    // Matched, the lighting uses α′ = 4α (core's blinn_exponent(state)): the greyed-out slider shows
    // that value, and the state keeps its own α′ for when the match is turned off.
    LabState matched = s;
    matched.blinn_exponent = blinn_exponent(s);
    ImGui::BeginDisabled(s.blinn_match);
    param_widget(s.blinn_match ? matched : s, panel, "blinn_exponent", "α′ (Blinn-Phong)");
    ImGui::EndDisabled();
    // Not in clip space: the division by w makes a directional light a point there.
    if (s.lighting == Lighting::BlinnPhong && s.viewer == Viewer::Infinite && s.space != Space::Clip &&
        only_directional_lights(s))
        note_text("Directional lights and the infinite viewer: l and v are the same at every point, so each "
                  "h = (l + v)/‖l + v‖ is one vector for the whole frame, which a renderer can compute once "
                  "instead of per pixel.");
    param_widget(s, panel, "show.lobe_plot", "specular lobe plot");
    if (s.show.lobe_plot) draw_lobe_plot(s, info.readout);
}

// --- Viewer and space ---------------------------------------------------------------------------

// How points, normals, the light and v get into the chosen space (app/README.md, "The spaces").
std::vector<std::string> space_formulas(const LabState& s) {
    const bool local = s.viewer == Viewer::Local;
    const LightAttach on = s.lights[std::size_t(selected_light_index(s))].attach;
    const bool singular = is_singular(glm::mat3(model_matrix(s)));
    const auto normal = [&s, singular](const std::string& product, const char* result) {
        const std::string lhs = std::string(result) + " = ";
        switch (s.normal_transform) {
            case NormalTransform::Model: return lhs + product + " n_m   (the classic mistake)";
            case NormalTransform::Cofactor: return lhs + "cof(" + product + ") n_m";
            case NormalTransform::InverseTranspose:
                if (singular) return lhs + "cof(" + product + ") n_m   (M⁻ᵀ does not exist)";
                break;
        }
        return lhs + (product.size() > 1 ? "(" + product + ")" : product) + "⁻ᵀ n_m";
    };
    switch (s.space) {
        case Space::Object:
            return {"p_m, n_m as given (no transform)",
                    on == LightAttach::Object ? "L_m = L, given on the object (headlight)" : "L_m = M⁻¹ L_w",
                    local ? "e_m = (VM)⁻¹[0,0,0,1]ᵀ" : "v_m = M⁻¹(−look), normalised",
                    local ? "v_m = (e_m − p_m)/‖e_m − p_m‖" : ""};
        case Space::World:
            return {"p_w = M p_m", normal("M", "n_w"),
                    on == LightAttach::World    ? "L_w = L, given in the world (street light)"
                    : on == LightAttach::Object ? "L_w = M L_m (headlight)"
                                                : "L_w = V⁻¹ L_e (flashlight)",
                    local ? "e_w = V⁻¹[0,0,0,1]ᵀ" : "v_w = −look", local ? "v_w = (e_w − p_w)/‖e_w − p_w‖" : ""};
        case Space::Eye:
            return {"p_e = VM p_m", normal("VM", "n_e"),
                    on == LightAttach::Camera ? "L_e = L, given on the camera (flashlight)" : "L_e = V L_w",
                    local ? "v_e = −p_e/‖p_e‖  (the eye is the origin)" : "v_e = (0,0,1)"};
        case Space::Clip:
            return {"p_c = PVM p_m / w", normal("A", "n_c"),
                    "A = the upper 3×3 of PVM: a projective map has no single 3×3 normal matrix", "L_c = PV L_w / w",
                    "v_c = (0,0,−1): the eye is at infinity (both viewers)"};
        case Space::Tangent:
            return {"p_e = VM p_m", normal("VM", "n_e"), "T_e = VM T_m made ⊥ n_e, B_e = s n_e × T_e",
                    "per vertex and light: l_t = [T_e B_e n_e]ᵀ l_e, v_t = [T_e B_e n_e]ᵀ v_e",
                    "n_t = the normal map's texel as it is ((0,0,1) without a map)"};
    }
    return {};
}

const char* space_why(Space space) {
    switch (space) {
        case Space::Object:
            return "Object space: per vertex only gl_Position; the light and the eye are brought to the object "
                   "once per frame. Equivalent only while M preserves angles.";
        case Space::World:
            return "World space: lights placed in the world (street lights) cost nothing; each vertex pays for "
                   "p_w and n_w.";
        case Space::Eye:
            return "Eye space: the eye is at the origin, so v costs nothing, and a light on the camera "
                   "(flashlight) is free.";
        case Space::Clip: return "Clip space: it looks cheap, but the lighting comes out wrong.";
        case Space::Tangent:
            return "Tangent space: each vertex moves l and v into its frame T, B, N, so the normal map's normal "
                   "is used as it is: no matrix per pixel.";
    }
    return "";
}

void cost_rows(const char* heading, const std::vector<CostItem>& items, int total) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextDisabled("%s", heading);
    for (const CostItem& item : items) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::Indent();
        ImGui::TextWrapped("%s", pretty(item.what).c_str());
        ImGui::Unindent();
        ImGui::TableSetColumnIndex(1);
        ImGui::Text("%d", item.multiplications);
    }
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::Indent();
    ImGui::TextUnformatted("total");
    ImGui::Unindent();
    ImGui::TableSetColumnIndex(1);
    ImGui::Text("%d", total);
}

void cost_table(const LabState& s) {
    const SpaceCost cost = space_cost(s);
    if (!ImGui::BeginTable("costs", 2, ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_RowBg)) return;
    ImGui::TableSetupColumn("matrix-vector products", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("count", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableHeadersRow();
    cost_rows("per vertex", cost.per_vertex, cost.vertex_total());
    cost_rows("per frame", cost.per_frame, cost.frame_total());
    ImGui::EndTable();
}

void space_group(LabState& s, PanelState& panel) {
    param_widget(s, panel, "viewer", "Viewer");
    param_widget(s, panel, "space", "Space");
    ImGui::Spacing();
    for (const std::string& line : space_formulas(s)) {
        if (line.empty()) continue;
        ImGui::Bullet();
        ImGui::TextWrapped("%s", line.c_str());
    }
    if (selected_light(s).type == LightType::Directional)
        note_text(s.space == Space::Clip
                      ? "The light is directional, L = (d, 0), until P: after the division by w it is a point, the "
                        "vanishing point of its direction."
                      : "The light is directional: L = (d, 0) with w = 0, so the translations do not move it, and "
                        "l = d/‖d‖ at every point.");
    ImGui::Spacing();
    cost_table(s);
    note_text(space_why(s.space));
    if (s.space == Space::Clip)
        warning_box("Don't light in clip space: only a similarity keeps angles, and the projection is not one (it "
                    "is not even affine). n·l, r·v and n·h come out wrong, and the picture differs from object, world "
                    "and eye space.");
    if (s.space == Space::Object && !is_uniform(s.scale) && !is_singular(glm::mat3(model_matrix(s))))
        warning_box("The scale is nonuniform: M⁻¹ does not preserve angles, so n·l, r·v and n·h measured in object "
                    "space differ from world and eye space, and so does the picture.");
}

// --- Model --------------------------------------------------------------------------------------

// Three sliders over a comfortable range; ctrl+click types any value in the table's range.
// With lock on, the component the user moved sets all three.
void vec3_slider(LabState& s, PanelState& panel, const char* name, const char* label, float shown_range,
                 const char* format, bool lock = false) {
    const Param* p = find_param(name);
    glm::vec3& v = std::get<Vec3Access>(p->access)(s);
    const glm::vec3 before = v;
    const bool changed = ImGui::SliderFloat3(fitted_label(label).c_str(), &v.x, -shown_range, shown_range, format);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\nctrl+click to type a value in [%g, %g]", p->meaning.c_str(), double(p->min),
                          double(p->max));
    frame_if_highlighted(panel, name);
    if (!changed) return;
    v = glm::clamp(v, p->min, p->max);
    if (lock)
        for (int i = 0; i < 3; ++i)
            if (v[i] != before[i]) v = glm::vec3(v[i]);
}

const char* scale_status(const LabState& s) {
    const glm::vec3& k = s.scale;
    if (k.x == 0.0f || k.y == 0.0f || k.z == 0.0f) return "A zero scale flattens the model: M is singular.";
    if (!is_uniform(k)) return "Nonuniform scale: M does not preserve angles, so normals need M⁻ᵀ.";
    if (k.x * k.y * k.z < 0.0f) return "A negative scale mirrors the model (det M < 0).";
    return "Uniform scale: M is a similarity and preserves angles.";
}

void model_group(LabState& s, PanelState& panel) {
    vec3_slider(s, panel, "scale", "Scale", 3.0f, "%.2f", panel.uniform_scale);
    fitted_checkbox("uniform (x = y = z)", &panel.uniform_scale);
    note_text(scale_status(s));
    vec3_slider(s, panel, "rotate", "Rotate °", 180.0f, "%.0f");
    vec3_slider(s, panel, "translate", "Translate", 3.0f, "%.2f");
    if (ImGui::Button("Reset model")) {
        s.scale = glm::vec3(1.0f);
        s.rotate = s.translate = glm::vec3(0.0f);
    }
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("M = T R S;  ctrl+click a slider to type");
    ImGui::PopStyleColor();
}

// --- Light, mesh, camera, overlays, mistakes, view ----------------------------------------------

// Which light the gizmos, the readout and the controls below show: one button per light.
void selected_light_buttons(LabState& s, PanelState& panel) {
    ImGui::BeginGroup();
    ImGui::TextUnformatted("Selected");
    for (int i = 1; i <= s.light_count; ++i) {
        ImGui::SameLine();
        ImGui::RadioButton(std::to_string(i).c_str(), &s.selected_light, i);
    }
    ImGui::EndGroup();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", find_param("light.selected")->meaning.c_str());
    frame_if_highlighted(panel, "light.selected");
}

// The lights (how many, which one is shown, its type, frame, position and colour), then the material.
void light_group(LabState& s, PanelState& panel) {
    if (param_widget(s, panel, "lights", "Lights")) s.selected_light = std::min(s.selected_light, s.light_count);
    if (s.light_count > 1) selected_light_buttons(s, panel);
    const std::string light = "light" + std::to_string(selected_light_index(s) + 1);
    const bool directional = selected_light(s).type == LightType::Directional;
    param_widget(s, panel, (light + ".type").c_str(), "Type");
    param_widget(s, panel, (light + ".attach").c_str(), "Light on");
    param_widget(s, panel, (light + ".position").c_str(), directional ? "Direction" : "Position");
    param_widget(s, panel, (light + ".color").c_str(), "Light colour");
    ImGui::Spacing();
    param_widget(s, panel, "material.color", "Colour C");
    param_widget(s, panel, "material.ka", "ka");
    param_widget(s, panel, "material.kd", "kd");
    param_widget(s, panel, "material.ks", "ks");
}

// The keys of the "Light and material" group: the lights' and the material's.
const std::vector<std::string>& light_and_material_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> found;
        for (const std::string& name : param_names())
            if (name != "lighting" && (name.rfind("light", 0) == 0 || name.rfind("material.", 0) == 0))
                found.push_back(name);
        return found;
    }();
    return keys;
}

void mesh_error_text(const FrameInfo& info) {
    if (info.mesh_error.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, palette().warning);
    ImGui::TextWrapped("%s", info.mesh_error.c_str());
    ImGui::PopStyleColor();
}

void mesh_group(LabState& s, UiState& ui, const FrameInfo& info) {
    PanelState& panel = ui.panel;
    if (ImGui::BeginCombo("Mesh", is_builtin_mesh(s.mesh) ? s.mesh.c_str() : "OBJ file")) {
        for (const std::string& name : builtin_mesh_names())
            if (ImGui::Selectable(name.c_str(), s.mesh == name)) s.mesh = name;
        ImGui::EndCombo();
    }
    frame_if_highlighted(panel, "mesh");
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::InputTextWithHint("##obj", "an .obj file, then Enter", &ui.obj_path_field,
                                 ImGuiInputTextFlags_EnterReturnsTrue))
        s.mesh = ui.obj_path_field;
    obj_file_choices(s, ui);
    param_widget(s, panel, "tessellation", "Tessellation");
    mesh_error_text(info);
}

// The map (a built-in one; a PNG is set by its path, with --set or in a lesson), its strength and tiling.
void normal_map_group(LabState& s, PanelState& panel) {
    const bool from_file = !is_builtin_normal_map(s.normal_map.source);
    const std::string shown = from_file ? std::filesystem::path(s.normal_map.source).filename().string()
                                        : s.normal_map.source;
    if (ImGui::BeginCombo(fitted_label("Map").c_str(), shown.c_str())) {
        for (const std::string& name : builtin_normal_map_names())
            if (ImGui::Selectable(name.c_str(), name == s.normal_map.source)) s.normal_map.source = name;
        ImGui::EndCombo();
    }
    frame_if_highlighted(panel, "normal_map");
    param_widget(s, panel, "normal_map.strength", "Strength");
    param_widget(s, panel, "normal_map.tiling", "Tiling");
    if (s.normal_map.source != "none" && s.shading != Shading::Phong)
        note_text("The map is read per pixel: it shows with Phong shading.");
    note_text("Each texel is a normal in the surface's tangent frame: x along T (where u grows), y along B (where v "
              "grows), z along N. Tangent space lights with it as it is; the other spaces carry it there with T, B, "
              "N.");
}

void camera_group(LabState& s, PanelState& panel) {
    param_widget(s, panel, "camera.eye", "Eye e");
    param_widget(s, panel, "camera.target", "Target");
    param_widget(s, panel, "camera.fov", "Field of view °");
    param_widget(s, panel, "camera.near", "Near plane");
    param_widget(s, panel, "camera.far", "Far plane");
    if (ImGui::Button("Reset view")) s.camera = Camera{};
}

void overlays_group(LabState& s, PanelState& panel) {
    param_widget(s, panel, "show.gizmos", "n l v r h arrows at the pick");
    param_widget(s, panel, "show.tangent_frame", "T B N with them (the tangent frame)");
    param_widget(s, panel, "show.normals", "normal hedgehog");
    param_widget(s, panel, "show.view_vectors", "v hedgehog");
    param_widget(s, panel, "show.observer", "watch from the side (the eye drawn)");
    param_widget(s, panel, "show.heatmap", "angle-error heatmap");
    param_widget(s, panel, "show.code", "the code behind the picture (C)");
    if (s.show.heatmap)
        note_text("Each pixel coloured by the angle between the normal used and the correct one (M⁻ᵀ): "
                  "dark violet is 0°, yellow 90° or more. All violet when the transform is correct.");
}

// The keys each half has its own value of: compare.left.KEY on the left, KEY on the right.
std::vector<std::string> compared_keys(Compare what) {
    if (what == Compare::Lighting) return {"lighting", "exponent", "blinn_exponent"};
    if (what == Compare::Off) return {};
    return {compared_key(what)};
}

// The label of a compared parameter's widget, as its own group words it.
const char* compared_label(const std::string& key) {
    static const std::pair<const char*, const char*> labels[] = {{"shading", "Shading"},
                                                                 {"lighting", "Lighting"},
                                                                 {"exponent", "α (Phong)"},
                                                                 {"blinn_exponent", "α′ (Blinn-Phong)"},
                                                                 {"viewer", "Viewer"},
                                                                 {"space", "Space"},
                                                                 {"normal_transform", "Normals by"},
                                                                 {"material.ka", "ka"},
                                                                 {"material.kd", "kd"},
                                                                 {"material.ks", "ks"}};
    for (const auto& [name, label] : labels)
        if (key == name) return label;
    return key.c_str();
}

void compare_group(LabState& s, PanelState& panel) {
    // Only the shading has three bands: another comparison chosen here drops them (validate's rule).
    if (param_widget(s, panel, "compare.what", "Halves differ in") && s.compare.what != Compare::Shading &&
        s.compare.what != Compare::Off)
        s.compare.three = false;
    if (s.compare.what == Compare::Off) {
        note_text("Pick a parameter: the left half gets its own value of it, the right half keeps the lab's. D "
                  "turns the last comparison on and off.");
        return;
    }
    if (s.compare.what == Compare::Shading)
        param_widget(s, panel, "compare.three", "flat | Gouraud | Phong: all three");
    if (band_count(s) == 3) {
        note_text("Three bands at fixed thirds: flat, Gouraud and Phong shading, left to right (the lab's own "
                  "shading is not used). The readout and the arrows are the pick's band's.");
        return;
    }
    note_text(("left: " + half_caption(s, Half::Left) + " | right: " + half_caption(s, Half::Right) +
               "; drag the divider. The readout and the arrows are the pick's half's.")
                  .c_str());
    param_widget(s, panel, "compare.divider", "Divider");
    for (const auto& [heading, prefix] : {std::pair("Left half", "compare.left."), std::pair("Right half", "")}) {
        ImGui::Separator();
        ImGui::TextDisabled("%s", heading);
        for (const std::string& key : compared_keys(s.compare.what)) {
            const std::string name = prefix + key;
            param_widget(s, panel, name.c_str(), compared_label(key));
        }
    }
}

const std::vector<std::string>& compare_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const std::string& name : param_names())
            if (name.rfind("compare", 0) == 0) k.push_back(name);
        return k;
    }();
    return keys;
}

// A switch with its one-line explanation of what goes wrong; returns the new value.
bool mistake_switch(PanelState& panel, bool on, const char* label, const char* why, const char* param = "") {
    fitted_checkbox(label, &on);
    frame_if_highlighted(panel, param);
    ImGui::Indent();
    note_text(why);
    ImGui::Unindent();
    return on;
}

void mistakes_group(LabState& s, PanelState& panel) {
    s.mistake.unnormalized_halfway = mistake_switch(
        panel, s.mistake.unnormalized_halfway, "h = ½(l+v), not normalised",
        "|½(l+v)| = cos(½∠(l,v)) < 1, so n·h is too small: the highlight shrinks and dims, most where l and v are "
        "far apart (Blinn-Phong).",
        "mistake.unnormalized_halfway");
    s.mistake.no_renormalize = mistake_switch(
        panel, s.mistake.no_renormalize, "normal never renormalised",
        "The normal is used as it comes (Phong shading): a scale in the normal matrix changes its length (normals "
        "by M under scale 2 double n·l, and the diffuse term clamps), and interpolation shortens it between the "
        "vertices, so the highlight sags in a pattern that follows the triangles.",
        "mistake.no_renormalize");
    const bool by_model = mistake_switch(
        panel, s.normal_transform == NormalTransform::Model, "normals transformed by M",
        "Right for rotations and uniform scale; under a nonuniform scale M n is no longer perpendicular to the "
        "surface. Try scale = 1, 0.3, 1.");
    if (by_model != (s.normal_transform == NormalTransform::Model))
        s.normal_transform = by_model ? NormalTransform::Model : NormalTransform::InverseTranspose;
    const bool in_clip = mistake_switch(
        panel, s.space == Space::Clip, "lighting in clip space",
        "The projection is not a similarity: it distorts angles, so n·l, r·v, n·h and the picture come out wrong.");
    if (in_clip != (s.space == Space::Clip)) s.space = in_clip ? Space::Clip : Space::Eye;
    s.mistake.map_without_tbn = mistake_switch(
        panel, s.mistake.map_without_tbn, "normal map without T, B, N",
        "The map's normal is taken as if it were already in the lighting space: every point of a bumpy sphere is "
        "lit as if it faced +z, so the shape is lost (with a normal map, outside tangent space).",
        "mistake.map_without_tbn");
}

// Radio buttons in a row that wraps where the panel is narrow; chosen is the index of the one on.
void radio_row(std::initializer_list<const char*> labels, int& chosen) {
    int i = 0;
    for (const char* label : labels) {
        if (i > 0) same_line_if_fits(radio_button_width(label));
        ImGui::RadioButton(label, &chosen, i++);
    }
}

// Saving a picture (ui/picture_export.h): its size, the panes or not, and the button (F12 too).
void export_controls(ExportSettings& exporting) {
    ImGui::Separator();
    ImGui::TextUnformatted("Save a picture (F12)");
    int resolution = int(exporting.resolution);
    radio_row({"the window's", "1920x1080", "3840x2160", "W x H"}, resolution);
    exporting.resolution = ExportResolution(resolution);
    if (exporting.resolution == ExportResolution::Custom) {
        ImGui::InputInt2(fitted_label("pixels").c_str(), &exporting.custom.x);
        exporting.custom = glm::clamp(exporting.custom, glm::ivec2(kMinExportSide), glm::ivec2(kMaxExportSide));
    }
    fitted_checkbox("with the panes", &exporting.with_panels);
    if (ImGui::Button("Save picture")) exporting.requested = true;
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("to %s", exporting.folder.string().c_str());  // a long folder wraps, never clipped
    ImGui::PopStyleColor();
}

// Recording an animation (ui/animation_export.h) at the picture's size: what, how many frames, Start.
void record_controls(RecordSettings& recording) {
    ImGui::Separator();
    ImGui::TextUnformatted("Record a GIF");
    int kind = int(recording.kind);
    radio_row({"orbit", "sweep", "toggle"}, kind);
    recording.kind = AnimationKind(kind);
    if (recording.kind == AnimationKind::Sweep) {
        ImGui::InputText(fitted_label("KEY=FROM..TO").c_str(), &recording.sweep);
        fitted_checkbox("logarithmic steps", &recording.logarithmic);
    }
    if (recording.kind == AnimationKind::Toggle) ImGui::InputText(fitted_label("KEY=A,B").c_str(), &recording.toggle);
    ImGui::SliderInt(fitted_label("frames").c_str(), &recording.frames, kMinAnimationFrames, kMaxAnimationFrames);
    ImGui::SliderInt(fitted_label("fps").c_str(), &recording.fps, int(kMinAnimationFps), int(kMaxAnimationFps));
    std::string error;
    if (!chosen_animation(recording, error)) {
        ImGui::PushStyleColor(ImGuiCol_Text, palette().warning);
        ImGui::TextWrapped("%s", error.c_str());
        ImGui::PopStyleColor();
    } else if (ImGui::Button("Start recording")) {
        recording.requested = true;
    }
}

// How the window looks (the UI state, never a lab parameter): the theme and the antialiasing.
void view_group(UiState& ui) {
    ImGui::TextUnformatted("Theme");
    int theme = int(ui.theme);
    for (std::size_t i = 0; i < theme_names().size(); ++i) {
        if (i > 0) same_line_if_fits(radio_button_width(theme_names()[i].c_str()));
        ImGui::RadioButton(theme_names()[i].c_str(), &theme, int(i));
    }
    ui.theme = Theme(theme);
    fitted_checkbox("antialiasing (multisampled edges)", &ui.antialiasing);
    fitted_checkbox("readout pinned at the top", &ui.panel.readout_pinned);
    export_controls(ui.exporting);
    record_controls(ui.recording);
}

// On the readout's header, at its right: keep it at the top of the panel, or let it scroll.
void pin_button(PanelState& panel) {
    const char* label = panel.readout_pinned ? "unpin" : "pin";
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - button_width(label));
    if (ImGui::SmallButton(label)) panel.readout_pinned = !panel.readout_pinned;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(panel.readout_pinned ? "Let the readout scroll with the rest of the panel"
                                               : "Keep the readout at the top while the panel scrolls");
}

}  // namespace

// The panels never take more than this share of the window's width.
constexpr float kMostOfTheWidthForPanels = 0.62f;

// How much the text font (the UI scale) has grown from its design size.
static float font_growth() {
    const ImGuiIO& io = ImGui::GetIO();
    return io.Fonts->Fonts.empty() ? 1.0f : design_scale(io.Fonts->Fonts[0]->FontSize);
}

PanelWidths panel_widths(const UiState& ui, const SidePane* pane, bool code_pane) {
    const float growth = font_growth();
    const bool side = ui.show_panel && ui.show_side_pane && pane, code = ui.show_panel && code_pane;
    PanelWidths w{ui.show_panel ? ui.panel_width * growth : 0.0f,
                  side   ? pane->width_in_points() * growth
                  : code ? kCodePaneWidth * growth
                         : 0.0f,
                  side, code};
    const float room = kMostOfTheWidthForPanels * ImGui::GetIO().DisplaySize.x;
    if (room > 0.0f && w.panel + w.pane > room) {  // a small window: both give way, the 3D view stays
        const float shrink = room / (w.panel + w.pane);
        w.panel *= shrink;
        w.pane *= shrink;
    }
    return w;
}

void draw_side_pane(SidePane& pane, float width, float height, LabState& s, UiState& ui, const FrameInfo& info,
                    const UiFonts& fonts) {
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::Begin(kSidePaneWindowName, nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoTitleBar);
    pane.draw(s, ui, info, fonts);
    ImGui::End();
}

namespace {

// What each group draws, in the order of panel_groups().
using GroupBody = void (*)(LabState&, UiState&, const FrameInfo&, const UiFonts&);
const std::vector<std::pair<PanelGroup, GroupBody>>& groups() {
    static const std::vector<std::pair<PanelGroup, GroupBody>> list{
        {{kReadoutGroup, {"pick.active", "pick.position"}, true},
         [](LabState& s, UiState&, const FrameInfo& info, const UiFonts& fonts) { draw_readout(s, info, fonts); }},
        {{"Shading and lighting",
          {"shading", "lighting", "exponent", "blinn_exponent", "blinn_match", "show.lobe_plot"},
          true},
         [](LabState& s, UiState& ui, const FrameInfo& info, const UiFonts&) { shading_group(s, ui.panel, info); }},
        {{"Viewer and space", {"viewer", "space"}, true},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { space_group(s, ui.panel); }},
        {{"Model", {"scale", "rotate", "translate"}, true},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { model_group(s, ui.panel); }},
        {{"Normal transform", {"normal_transform"}, true},
         [](LabState& s, UiState& ui, const FrameInfo& info, const UiFonts& fonts) {
             draw_normal_transform(s, ui.panel, info, fonts);
         }},
        {{"Light and material", light_and_material_keys(), false},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { light_group(s, ui.panel); }},
        {{"Mesh", {"mesh", "tessellation"}, false},
         [](LabState& s, UiState& ui, const FrameInfo& info, const UiFonts&) { mesh_group(s, ui, info); }},
        {{"Normal map", {"normal_map", "normal_map.strength", "normal_map.tiling"}, false},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { normal_map_group(s, ui.panel); }},
        {{"Camera", {"camera.eye", "camera.target", "camera.fov", "camera.near", "camera.far"}, false},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { camera_group(s, ui.panel); }},
        {{"Compare view", compare_keys(), false},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { compare_group(s, ui.panel); }},
        {{"Overlays",
          {"show.gizmos", "show.tangent_frame", "show.normals", "show.view_vectors", "show.observer", "show.heatmap",
           "show.code"},
          false},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { overlays_group(s, ui.panel); }},
        {{"Classic mistakes",
          {"mistake.unnormalized_halfway", "mistake.no_renormalize", "mistake.map_without_tbn"},
          false},
         [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { mistakes_group(s, ui.panel); }},
        {{"View", {}, false}, [](LabState&, UiState& ui, const FrameInfo&, const UiFonts&) { view_group(ui); }},
        {{"Files", {}, false}, [](LabState& s, UiState& ui, const FrameInfo&, const UiFonts&) { file_group(s, ui); }},
    };
    return list;
}

// The group's header (opened once when a new step points at it) and, when open, its body.
void draw_group(const PanelGroup& group, GroupBody body, bool highlight_changed, LabState& s, UiState& ui,
                const FrameInfo& info, const UiFonts& fonts) {
    const bool pointed_at = points_at(group, ui.panel.highlight);
    if (highlight_changed && pointed_at) ImGui::SetNextItemOpen(true);  // once: the student may close it again
    if (pointed_at) ImGui::PushStyleColor(ImGuiCol_Text, palette().highlight);
    const bool readout = group.title == std::string(kReadoutGroup);
    ImGuiTreeNodeFlags flags = group.open_at_first ? ImGuiTreeNodeFlags_DefaultOpen : 0;
    if (readout) flags |= ImGuiTreeNodeFlags_AllowItemOverlap;  // the pin button sits on the header
    const bool open = ImGui::CollapsingHeader(group.title, flags);
    if (pointed_at) ImGui::PopStyleColor();
    if (readout) pin_button(ui.panel);
    if (open) body(s, ui, info, fonts);
}

}  // namespace

bool points_at(const PanelGroup& group, const std::vector<std::string>& highlight) {
    for (const std::string& key : highlight)
        if (std::find(group.keys.begin(), group.keys.end(), key) != group.keys.end() ||
            (group.title == std::string(kReadoutGroup) && key.rfind("readout.", 0) == 0))
            return true;
    return false;
}

const std::vector<PanelGroup>& panel_groups() {
    static const std::vector<PanelGroup> list = [] {
        std::vector<PanelGroup> about;
        for (const auto& [group, body] : groups()) about.push_back(group);
        return about;
    }();
    return list;
}

void draw_panel(float width, LabState& s, UiState& ui, const FrameInfo& info, const UiFonts& fonts) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - width, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y));
    ImGui::Begin(kPanelWindowName, nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);

    for (const std::string& w : info.warnings) warning_box(sentence(w).c_str());
    if (!info.mesh_error.empty()) warning_box(info.mesh_error.c_str());
    PanelState& panel = ui.panel;
    const bool highlight_changed = ui.highlight != panel.highlight || ui.task_keys != panel.task_keys;
    if (highlight_changed) {  // a new step: open its groups, bring the first control its task names into view
        panel.highlight = ui.highlight;
        panel.task_keys = ui.task_keys;
        for (const std::string& key : ui.task_keys)
            if (std::find(panel.highlight.begin(), panel.highlight.end(), key) == panel.highlight.end())
                panel.highlight.push_back(key);  // what a task checks is framed too
        panel.scroll_to = panel.task_keys.empty() ? panel.highlight : panel.task_keys;
    }
    const auto& all = groups();
    // The readout, pinned, stays at the top (at most about half the panel, scrolling on its own),
    // and the other groups scroll below it.
    if (panel.readout_pinned) {
        const float most = 0.5f * ImGui::GetContentRegionAvail().y;
        const float height = std::clamp(panel.readout_height, ImGui::GetFrameHeightWithSpacing(), most);
        ImGui::BeginChild("##readout", ImVec2(0.0f, height));
        ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.5f);
        draw_group(all.front().first, all.front().second, highlight_changed, s, ui, info, fonts);
        ImGui::PopItemWidth();
        // The cursor is below the top padding and the content; the bottom padding and one more (the
        // rounding of the rows) keep a scrollbar away when it all fits.
        panel.readout_height = ImGui::GetCursorPosY() + 2.0f * ImGui::GetStyle().WindowPadding.y;
        ImGui::EndChild();
        ImGui::Separator();  // where the readout's scrolling ends and the controls' begins
    }
    ImGui::BeginChild("##controls");
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.5f);
    for (std::size_t i = panel.readout_pinned ? 1 : 0; i < all.size(); ++i)
        draw_group(all[i].first, all[i].second, highlight_changed, s, ui, info, fonts);
    ImGui::PopItemWidth();
    ImGui::EndChild();
    ImGui::End();
    panel.scroll_to.clear();  // a control not drawn (its group closed) is not scrolled to later
}

}  // namespace shadelab
