#include "ui/gizmos.h"

#include "core/camera_control.h"
#include "core/spaces.h"
#include "core/transforms.h"
#include "ui/theme.h"

#include <algorithm>

namespace shadelab {

namespace {
constexpr float kArrowLength = 0.55f;  // world units; the built-in meshes fit the unit sphere
constexpr float kSunArrowLength = 0.45f;
constexpr float kLightMarkerRadius = 0.05f, kEyeMarkerRadius = 0.07f;
constexpr float kHedgehogLength = 0.12f;
constexpr std::size_t kMaxHedgehogs = 1500;
constexpr float kLineWidth = 1.6f, kOutlineWidth = 1.2f, kMinShaftRadius = 1.3f;  // design points

glm::mat4 view_projection(const FrameInfo& info) {
    return projection_matrix(info.viewer, info.view.aspect()) * view_matrix(info.viewer);
}

// The styles of the vectors in each theme's colours, in the order of Theme.
template <std::size_t N>
using ThemedStyles = std::array<std::array<VectorStyle, N>, 3>;

const ThemedStyles<5>& themed_vector_styles() {
    static const ThemedStyles<5> styles = [] {
        const VectorStyle names[5] = {{"n", "surface normal", {}},
                                      {"l", "to the light", {}},
                                      {"v", "to the eye", {}},
                                      {"r", "l reflected about n", {}},
                                      {"h", "halfway between l and v", {}}};
        ThemedStyles<5> all;
        for (const Theme theme : {Theme::Dark, Theme::Light, Theme::HighContrast})
            for (std::size_t i = 0; i < 5; ++i) {
                all[std::size_t(theme)][i] = names[i];
                all[std::size_t(theme)][i].color = theme_palette(theme).view.vectors[i];
            }
        return all;
    }();
    return styles;
}

}  // namespace

const std::array<VectorStyle, 2>& tangent_styles() {
    static const std::array<std::array<VectorStyle, 2>, 3> styles = [] {
        std::array<std::array<VectorStyle, 2>, 3> all;
        for (const Theme theme : {Theme::Dark, Theme::Light, Theme::HighContrast})
            all[std::size_t(theme)] = {
                VectorStyle{"T", "tangent: the way u grows", theme_palette(theme).view.vectors[6]},
                VectorStyle{"B", "bitangent: the way v grows", theme_palette(theme).view.vectors[7]}};
        return all;
    }();
    return styles[std::size_t(current_theme())];
}

std::optional<TangentFrame> world_tangent_frame(const LabState& state, const Mesh& mesh, const PickHit& at) {
    if (!mesh.has_tangent_frame() || at.triangle >= mesh.triangles.size()) return std::nullopt;
    const glm::uvec3 corners = mesh.triangles[at.triangle];
    glm::vec3 t(0.0f), n(0.0f);
    float handedness = 0.0f;
    for (int i = 0; i < 3; ++i) {
        t += at.barycentric[i] * glm::vec3(mesh.tangents[corners[i]]);
        n += at.barycentric[i] * mesh.normals[corners[i]];
        handedness += at.barycentric[i] * mesh.tangents[corners[i]].w;
    }
    const glm::mat3 model(model_matrix(state));
    const glm::vec3 world_n = safe_normalize(normal_matrix(model, NormalTransform::InverseTranspose).matrix * n);
    const glm::vec3 along = model * t;
    const glm::vec3 world_t = safe_normalize(along - glm::dot(along, world_n) * world_n);
    if (world_n == glm::vec3(0.0f) || world_t == glm::vec3(0.0f)) return std::nullopt;
    const float s = handedness < 0.0f ? -1.0f : 1.0f;
    return TangentFrame{world_t, s * glm::cross(world_n, world_t), world_n};
}

const std::array<VectorStyle, 5>& vector_styles() { return themed_vector_styles()[std::size_t(current_theme())]; }

const VectorStyle& correct_normal_style() {
    static const std::array<VectorStyle, 3> styles = [] {
        std::array<VectorStyle, 3> all;
        for (const Theme theme : {Theme::Dark, Theme::Light, Theme::HighContrast})
            all[std::size_t(theme)] = {"n (correct)", "normal by M⁻ᵀ", theme_palette(theme).view.vectors[5]};
        return all;
    }();
    return styles[std::size_t(current_theme())];
}

std::optional<glm::vec2> project_to_pixel(const FrameInfo& info, glm::vec3 world) {
    const glm::vec4 clip = view_projection(info) * glm::vec4(world, 1.0f);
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

static void add_arrows(const LabState& state, const FrameInfo& info, const Mesh& mesh, Gizmos& g) {
    const Readout& r = info.world_readout;
    const glm::vec3 origin = r.at.world_position;
    const SurfaceSample& s = r.sample;
    const LightSample& light = r.selected_light();  // l, r and h are the selected light's
    const glm::vec3 directions[5] = {s.n, light.l, s.v, light.terms.r, light.terms.h};
    for (std::size_t i = 0; i < 5; ++i) {
        const VectorStyle& style = vector_styles()[i];
        // h is drawn as computed, so the unnormalised mistake shows as a shorter arrow.
        const float length = kArrowLength * (i == 4 ? glm::length(directions[i]) : 1.0f);
        if (glm::length(directions[i]) < 1e-6f) continue;
        g.arrows.push_back({origin, directions[i], length, style.color});
        g.labels.push_back({origin + length * glm::normalize(directions[i]), origin, style.label, style.color});
    }
    if (state.show.tangent_frame) {
        if (const auto frame = world_tangent_frame(state, mesh, r.at)) {
            const std::pair<glm::vec3, const VectorStyle*> axes[3] = {
                {frame->t, &tangent_styles()[0]}, {frame->b, &tangent_styles()[1]}, {frame->n, &vector_styles()[0]}};
            for (const auto& [direction, style] : axes) {
                const char* label = style == &vector_styles()[0] ? "N" : style->label;
                g.arrows.push_back({origin, direction, kArrowLength, style->color});
                g.labels.push_back({origin + kArrowLength * direction, origin, label, style->color});
            }
        }
    }
    if (state.normal_transform == NormalTransform::InverseTranspose) return;
    LabState correct = state;
    correct.normal_transform = NormalTransform::InverseTranspose;
    correct.space = Space::World;
    const glm::vec3 n = make_readout(correct, mesh, info.view.size, r.at).sample.n;
    if (glm::length(n) <= 1e-6f) return;
    g.arrows.push_back({origin, n, kArrowLength, correct_normal_style().color});
    g.labels.push_back({origin + kArrowLength * n, origin, "n correct", correct_normal_style().color});
}

// Every light that shines: a point light at its position; a directional one as a sun kSunDistance
// out along its direction from the model's origin, with an arrow showing the way its light travels.
// The labels are in l's colour (a light's own may be the background's).
static void add_light_markers(const LabState& state, Gizmos& g) {
    const glm::vec3 model_origin = model_matrix(state) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const int count = std::clamp(state.light_count, 1, kMaxLights);
    const glm::vec3 label_color = vector_styles()[1].color;
    for (int i = 0; i < count; ++i) {
        const glm::vec4 light = light_in_world(state, i);
        const glm::vec3 color = state.lights[std::size_t(i)].color;
        const std::string label = count == 1 ? "light" : "light " + std::to_string(i + 1);
        if (state.lights[std::size_t(i)].type == LightType::Point) {
            g.markers.push_back({glm::vec3(light), kLightMarkerRadius, color});
            g.labels.push_back({glm::vec3(light), glm::vec3(light), label, label_color});
            continue;
        }
        const glm::vec3 towards = safe_normalize(glm::vec3(light));
        if (towards == glm::vec3(0.0f)) continue;  // a direction of zero length lights nothing
        const glm::vec3 sun = model_origin + kSunDistance * towards;
        g.markers.push_back({sun, kLightMarkerRadius, color});
        g.labels.push_back({sun, sun, label + ", directional", label_color});
        g.arrows.push_back({sun, -towards, kSunArrowLength, color});
    }
}

Gizmos build_gizmos(const LabState& state, const FrameInfo& info, const Mesh& mesh) {
    Gizmos g;
    if (state.show.normals || state.show.view_vectors) add_hedgehogs(state, info, mesh, g);
    if (state.show.gizmos && info.world_readout.hit) {
        add_arrows(state, info, mesh, g);
        add_light_markers(state, g);
    }
    if (state.show.observer) {
        const glm::vec3 eye = state.camera.eye, color = vector_styles()[2].color;
        g.markers.push_back({eye, kEyeMarkerRadius, color});
        g.labels.push_back({eye, eye, "eye", color});
    }
    return g;
}

OverlayStyle overlay_style(const FrameInfo& info) {
    const float s = info.view_scale;
    return {info.view.size, kLineWidth * s, kOutlineWidth * s, kMinShaftRadius * s, palette().view.outline};
}

void draw_overlay_geometry(const FrameInfo& info, const Gizmos& g, OverlayRenderer& overlays) {
    const Viewport& v = info.view;
    glViewport(v.origin.x, v.origin.y, v.size.x, v.size.y);
    const glm::mat4 vp = view_projection(info);
    const OverlayStyle style = overlay_style(info);
    overlays.draw_lines(g.hedgehogs, vp, style);
    overlays.draw_arrows(g.arrows, vp, info.viewer.eye, style);
    for (const Marker& m : g.markers) overlays.draw_marker(m.position, m.radius, m.color, vp, info.viewer.eye, style);
}

}  // namespace shadelab
