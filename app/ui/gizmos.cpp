#include "ui/gizmos.h"

#include "core/camera_control.h"
#include "core/spaces.h"
#include "core/transforms.h"
#include "ui/imgui_color.h"

#include <imgui.h>

#include <algorithm>

namespace shadelab {

namespace {
constexpr float kArrowLength = 0.55f;  // world units; the built-in meshes fit the unit sphere
constexpr float kHedgehogLength = 0.12f;
constexpr std::size_t kMaxHedgehogs = 1500;
constexpr float kSunArrowLength = 0.45f;

glm::mat4 view_projection(const LabState& state, const FrameInfo& info) {
    const Camera viewer = viewing_camera(state, info.view.aspect());
    return projection_matrix(viewer, info.view.aspect()) * view_matrix(viewer);
}
}  // namespace

const std::array<VectorStyle, 5>& vector_styles() {
    static const std::array<VectorStyle, 5> styles{{
        {"n", "surface normal", {1.00f, 1.00f, 1.00f}},
        {"l", "to the light", {1.00f, 0.80f, 0.10f}},
        {"v", "to the eye", {0.20f, 0.75f, 1.00f}},
        {"r", "l reflected about n", {1.00f, 0.30f, 0.85f}},
        {"h", "halfway between l and v", {0.30f, 1.00f, 0.40f}},
    }};
    return styles;
}

const VectorStyle& correct_normal_style() {
    static const VectorStyle style{"n (correct)", "normal by M⁻ᵀ", {0.62f, 0.55f, 1.00f}};
    return style;
}

std::optional<glm::vec2> project_to_pixel(const LabState& state, const FrameInfo& info, glm::vec3 world) {
    const glm::vec4 clip = view_projection(state, info) * glm::vec4(world, 1.0f);
    if (clip.w <= 1e-6f) return std::nullopt;
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const Viewport& v = info.view;
    const float x = float(v.origin.x) + (ndc.x * 0.5f + 0.5f) * float(v.size.x);
    const float y_up = float(v.origin.y) + (ndc.y * 0.5f + 0.5f) * float(v.size.y);
    return glm::vec2(x, info.flip_y(y_up));
}

static void add_hedgehogs(const LabState& state, const FrameInfo& info, const Mesh& mesh, Gizmos& g) {
    const glm::mat4 model = model_matrix(state);
    const glm::mat3 used = normal_matrix(glm::mat3(model), state.normal_transform).matrix;
    const glm::mat3 correct = normal_matrix(glm::mat3(model), NormalTransform::InverseTranspose).matrix;
    const bool wrong = state.normal_transform != NormalTransform::InverseTranspose;
    const LightingFrame world_frame = [&] {
        LabState world = state;
        world.space = Space::World;
        return make_lighting_frame(world, info.view.aspect());
    }();
    const std::size_t step = std::max<std::size_t>(1, mesh.positions.size() / kMaxHedgehogs);
    for (std::size_t i = 0; i < mesh.positions.size(); i += step) {
        const glm::vec3 p = model * glm::vec4(mesh.positions[i], 1.0f);
        if (state.show.normals) {
            const glm::vec3 n = safe_normalize(used * mesh.normals[i]);
            g.hedgehogs.push_back({p, p + kHedgehogLength * n, vector_styles()[0].color});
            if (wrong) {
                const glm::vec3 c = safe_normalize(correct * mesh.normals[i]);
                g.hedgehogs.push_back({p, p + kHedgehogLength * c, correct_normal_style().color});
            }
        }
        if (state.show.view_vectors) {
            // Only where the eye sees the surface; long enough, seen from the side, to converge visibly.
            const glm::vec3 v = world_frame.local_viewer ? safe_normalize(world_frame.eye - p) : world_frame.view_dir;
            const glm::vec3 n = safe_normalize(correct * mesh.normals[i]);
            const float length = (state.show.observer ? 4.0f : 1.5f) * kHedgehogLength;
            if (glm::dot(n, v) > 0.0f) g.hedgehogs.push_back({p, p + length * v, vector_styles()[2].color});
        }
    }
}

static void add_light_markers(const LabState& state, Gizmos& g) {
    const glm::vec3 model_origin = model_matrix(state) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const int count = std::clamp(state.light_count, 1, kMaxLights);
    for (int i = 0; i < count; ++i) {
        const glm::vec4 light = light_in_world(state, i);
        const glm::vec3 color = state.lights[std::size_t(i)].color;
        const std::string label = count == 1 ? "light" : "light " + std::to_string(i + 1);
        if (state.lights[std::size_t(i)].type == LightType::Point) {
            g.lights.push_back({glm::vec3(light), color, label});
            continue;
        }
        const glm::vec3 towards = safe_normalize(glm::vec3(light));
        if (towards == glm::vec3(0.0f)) continue;  // a direction of zero length lights nothing
        const glm::vec3 sun = model_origin + kSunDistance * towards;
        g.lights.push_back({sun, color, label + ", directional"});
        g.arrows.push_back({sun, -towards, kSunArrowLength, color});
    }
}

Gizmos build_gizmos(const LabState& state, const FrameInfo& info, const Mesh& mesh) {
    Gizmos g;
    if (state.show.normals || state.show.view_vectors) add_hedgehogs(state, info, mesh, g);
    const Readout& r = info.world_readout;
    if (!state.show.gizmos || !r.hit) return g;
    add_light_markers(state, g);

    const glm::vec3 origin = r.at.world_position;
    const SurfaceSample& s = r.sample;
    const LightSample& light = r.selected_light();
    const glm::vec3 directions[5] = {s.n, light.l, s.v, light.terms.r, light.terms.h};
    for (std::size_t i = 0; i < 5; ++i) {
        const VectorStyle& style = vector_styles()[i];
        // h is drawn as computed, so the unnormalised mistake shows as a shorter arrow.
        const float length = kArrowLength * (i == 4 ? glm::length(directions[i]) : 1.0f);
        if (glm::length(directions[i]) < 1e-6f) continue;
        g.arrows.push_back({origin, directions[i], length, style.color});
        g.labels.push_back({origin + (length + 0.06f) * glm::normalize(directions[i]), style.label, style.color});
    }
    if (state.normal_transform != NormalTransform::InverseTranspose) {
        LabState correct = state;
        correct.normal_transform = NormalTransform::InverseTranspose;
        correct.space = Space::World;
        const glm::vec3 n = make_readout(correct, mesh, info.view.size, r.at).sample.n;
        if (glm::length(n) > 1e-6f) {
            g.arrows.push_back({origin, n, kArrowLength, correct_normal_style().color});
            g.labels.push_back({origin + (kArrowLength + 0.06f) * n, "n correct", correct_normal_style().color});
        }
    }
    return g;
}

void draw_overlay_geometry(const LabState& state, const FrameInfo& info, const Gizmos& g, OverlayRenderer& overlays) {
    const Viewport& v = info.view;
    glViewport(v.origin.x, v.origin.y, v.size.x, v.size.y);
    const glm::mat4 vp = view_projection(state, info);
    overlays.draw_lines(g.hedgehogs, vp);
    const glm::vec3 viewer = viewing_camera(state, v.aspect()).eye;
    overlays.draw_arrows(g.arrows, vp, viewer);
    for (const LightMarker& light : g.lights) overlays.draw_marker(light.world, 0.05f, light.color, vp, viewer);
    if (state.show.observer) overlays.draw_marker(state.camera.eye, 0.07f, vector_styles()[2].color, vp, viewer);
}

static void text_with_outline(ImDrawList* list, ImFont* font, float size, ImVec2 at, ImU32 color, const char* text) {
    const ImU32 shadow = IM_COL32(0, 0, 0, 200);
    for (const ImVec2 d : {ImVec2(-1, 0), ImVec2(1, 0), ImVec2(0, -1), ImVec2(0, 1), ImVec2(1, 1)})
        list->AddText(font, size, ImVec2(at.x + d.x, at.y + d.y), shadow, text);
    list->AddText(font, size, at, color, text);
}

void draw_labels(const LabState& state, const FrameInfo& info, const Gizmos& g, const UiFonts& fonts) {
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const float size = fonts.text->FontSize * 1.35f;
    const float points = 1.0f / info.pixels_per_point;
    const Viewport& v = info.view;  // labels stay inside the 3D view, off the panel
    const glm::vec2 corner = info.view_top_left() * points;
    list->PushClipRect(ImVec2(corner.x, corner.y),
                       ImVec2(float(v.origin.x + v.size.x) * points, corner.y + float(v.size.y) * points), true);
    for (const Label& label : g.labels) {
        const auto pixel = project_to_pixel(state, info, label.world);
        if (!pixel) continue;
        const ImVec2 extent = fonts.text->CalcTextSizeA(size, 1e9f, 0.0f, label.text.c_str());
        const ImVec2 at(pixel->x * points - extent.x / 2, pixel->y * points - extent.y / 2);
        text_with_outline(list, fonts.text, size, at, to_imu32(label.color), label.text.c_str());
    }
    for (const LightMarker& light : g.lights)
        if (const auto at = project_to_pixel(state, info, light.world))
            text_with_outline(list, fonts.text, fonts.text->FontSize, ImVec2(at->x * points + 10, at->y * points - 8),
                              to_imu32(light.color), light.label.c_str());
    if (state.show.observer)
        if (const auto eye = project_to_pixel(state, info, state.camera.eye))
            text_with_outline(list, fonts.text, fonts.text->FontSize, ImVec2(eye->x * points + 12, eye->y * points - 8),
                              to_imu32(vector_styles()[2].color), "eye");
    list->PopClipRect();
}

void draw_legend(const LabState& state, const FrameInfo& info, const UiFonts& fonts) {
    if (!state.show.gizmos || !info.readout.hit) return;
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const float points = 1.0f / info.pixels_per_point;
    const float line = fonts.text->FontSize * 1.3f;
    const bool wrong = state.normal_transform != NormalTransform::InverseTranspose;
    std::vector<VectorStyle> styles(vector_styles().begin(), vector_styles().begin() + 5);
    const std::string to_selected_light = "to light " + std::to_string(info.readout.light + 1);
    if (state.light_count > 1) styles[1].meaning = to_selected_light.c_str();  // l, r and h are that light's
    if (wrong) styles.push_back(correct_normal_style());
    const auto swatch = [&](ImVec2 at, const VectorStyle& s) {
        list->AddRectFilled(ImVec2(at.x, at.y + 3), ImVec2(at.x + line - 6, at.y + line - 3), to_imu32(s.color), 2.0f);
    };
    const ImU32 text_color = IM_COL32(230, 230, 230, 255), box_color = IM_COL32(20, 22, 26, 190);
    const float left = float(info.view.origin.x) * points + 12, bottom = float(info.framebuffer_size.y) * points - 12;

    // A small view (a thumbnail, a handout) gets one row of labels only, so the key covers little.
    if (float(info.view.size.y) * points < 24.0f * line) {
        float width = 0.0f;
        for (const VectorStyle& s : styles)
            width += line + fonts.text->CalcTextSizeA(fonts.text->FontSize, 1e9f, 0.0f, s.label).x + 12;
        const ImVec2 origin(left, bottom - line - 2);
        list->AddRectFilled(ImVec2(origin.x - 6, origin.y - 4), ImVec2(origin.x + width - 6, origin.y + line + 2),
                            box_color, 4.0f);
        float x = origin.x;
        for (const VectorStyle& s : styles) {
            swatch(ImVec2(x, origin.y), s);
            list->AddText(fonts.text, fonts.text->FontSize, ImVec2(x + line - 2, origin.y + 1), text_color, s.label);
            x += line + fonts.text->CalcTextSizeA(fonts.text->FontSize, 1e9f, 0.0f, s.label).x + 12;
        }
        return;
    }
    const ImVec2 origin(left, bottom - line * float(styles.size()) - 8);
    list->AddRectFilled(
        ImVec2(origin.x - 6, origin.y - 6),
        ImVec2(origin.x + 230.0f * design_scale(fonts.text->FontSize), origin.y + line * float(styles.size()) + 2),
        box_color, 4.0f);
    for (std::size_t i = 0; i < styles.size(); ++i) {
        const ImVec2 at(origin.x, origin.y + line * float(i));
        swatch(at, styles[i]);
        const std::string text = std::string(styles[i].label) + "  " + styles[i].meaning;
        list->AddText(fonts.text, fonts.text->FontSize, ImVec2(at.x + line + 2, at.y + 1), text_color, text.c_str());
    }
}

}  // namespace shadelab
