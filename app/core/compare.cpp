#include "core/compare.h"

#include "core/camera_control.h"
#include "core/framing.h"
#include "core/lighting.h"
#include "core/params.h"
#include "core/spaces.h"
#include "core/transforms.h"

#include <algorithm>

namespace shadelab {

namespace {

bool three_bands(const LabState& state) { return state.compare.what == Compare::Shading && state.compare.three; }

constexpr Shading kThreeBands[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};

// The left half: the state with the compared parameter taken from compare.left.
LabState left_half_state(const LabState& state) {
    LabState s = state;
    s.compare.what = Compare::Off;
    const CompareSide& left = state.compare.left;
    switch (state.compare.what) {
        case Compare::Off: break;
        case Compare::Shading: s.shading = left.shading; break;
        case Compare::Lighting:
            s.lighting = left.lighting;
            s.exponent = left.exponent;
            s.blinn_exponent = left.blinn_exponent;
            break;
        case Compare::Viewer: s.viewer = left.viewer; break;
        case Compare::Space: s.space = left.space; break;
        case Compare::NormalTransform: s.normal_transform = left.normal_transform; break;
        case Compare::Exponent: s.exponent = left.exponent; break;
        case Compare::BlinnExponent: s.blinn_exponent = left.blinn_exponent; break;
        case Compare::Ka: s.material.ka = left.ka; break;
        case Compare::Kd: s.material.kd = left.kd; break;
        case Compare::Ks: s.material.ks = left.ks; break;
    }
    return s;
}

// Where a place x of the camera's picture (a fraction of its width) is drawn from viewer: a lens
// moves it towards the centre by its factor.
float drawn_at(const LabState& state, const Camera& viewer, float aspect, float x) {
    return 0.5f + (x - 0.5f) * lens_of(viewing_camera(state, aspect), viewer);
}

}  // namespace

int band_count(const LabState& state) {
    if (state.compare.what == Compare::Off) return 1;
    return three_bands(state) ? 3 : 2;
}

LabState band_state(const LabState& state, int band) {
    LabState s = state;
    s.compare.what = Compare::Off;
    if (three_bands(state)) s.shading = kThreeBands[std::clamp(band, 0, 2)];
    else if (band == 0 && band_count(state) == 2) return left_half_state(state);
    return s;
}

int band_of_half(const LabState& state, Half half) { return half == Half::Left ? 0 : band_count(state) - 1; }

LabState half_state(const LabState& state, Half half) { return band_state(state, band_of_half(state, half)); }

std::vector<float> band_edges(const LabState& state) {
    switch (band_count(state)) {
        case 1: return {};
        case 2: return {state.compare.divider};
        default: return {1.0f / 3.0f, 2.0f / 3.0f};
    }
}

int band_at(const LabState& state, glm::vec3 object_point, glm::ivec2 view_size) {
    const std::vector<float> edges = band_edges(state);
    const int last = int(edges.size());
    if (last == 0) return 0;
    const float aspect = float(view_size.x) / float(view_size.y);
    const Camera camera = viewing_camera(state, aspect);
    const glm::vec4 clip = projection_matrix(camera, aspect) * view_matrix(camera) * model_matrix(state) *
                           glm::vec4(object_point, 1.0f);
    if (clip.w <= 0.0f) return last;  // behind the eye: drawn in none
    const float x = (clip.x / clip.w * 0.5f + 0.5f) * float(view_size.x);
    for (int band = 0; band < last; ++band)
        if (x < edges[std::size_t(band)] * float(view_size.x)) return band;
    return last;
}

float drawn_divider(const LabState& state, const Camera& viewer, float aspect) {
    return drawn_at(state, viewer, aspect, state.compare.divider);
}

std::vector<float> drawn_band_edges(const LabState& state, const Camera& viewer, float aspect) {
    std::vector<float> edges = band_edges(state);
    for (float& edge : edges) edge = drawn_at(state, viewer, aspect, edge);
    return edges;
}

float divider_drawn_at(const LabState& state, const Camera& viewer, float aspect, float x) {
    return std::clamp(0.5f + (x - 0.5f) / lens_of(viewing_camera(state, aspect), viewer), 0.0f, 1.0f);
}

std::string compared_key(Compare what) {
    switch (what) {
        case Compare::Off: return "";
        case Compare::Shading: return "shading";
        case Compare::Lighting: return "lighting";
        case Compare::Viewer: return "viewer";
        case Compare::Space: return "space";
        case Compare::NormalTransform: return "normal_transform";
        case Compare::Exponent: return "exponent";
        case Compare::BlinnExponent: return "blinn_exponent";
        case Compare::Ka: return "material.ka";
        case Compare::Kd: return "material.kd";
        case Compare::Ks: return "material.ks";
    }
    return "";
}

static const char* shading_name(Shading shading) {
    switch (shading) {
        case Shading::Flat: return "flat shading";
        case Shading::Gouraud: return "Gouraud shading";
        case Shading::Phong: return "Phong shading";
    }
    return "";
}

static const char* transform_name(NormalTransform transform) {
    switch (transform) {
        case NormalTransform::InverseTranspose: return "M⁻ᵀ (correct)";
        case NormalTransform::Model: return "M";
        case NormalTransform::Cofactor: return "cof(M)";
    }
    return "";
}

std::string half_caption(const LabState& state, Half half) { return band_caption(state, band_of_half(state, half)); }

std::string short_band_caption(const LabState& state, int band) {
    if (!three_bands(state)) return band_caption(state, band);
    switch (band_state(state, band).shading) {
        case Shading::Flat: return "flat";
        case Shading::Gouraud: return "Gouraud";
        case Shading::Phong: return "Phong";
    }
    return "";
}

std::string band_caption(const LabState& state, int band) {
    const LabState s = band_state(state, band);
    const LightingInputs in = lighting_inputs(s);
    switch (state.compare.what) {
        case Compare::Off: return "";
        case Compare::Shading: return shading_name(s.shading);
        case Compare::Lighting:
            return s.lighting == Lighting::Phong ? "Phong, α = " + format_float(in.exponent)
                                                 : "Blinn-Phong, α′ = " + format_float(in.exponent);
        case Compare::Viewer: return s.viewer == Viewer::Infinite ? "infinite viewer" : "local viewer";
        case Compare::Space: return std::string(space_name(s.space)) + " space";
        case Compare::NormalTransform: return transform_name(s.normal_transform);
        case Compare::Exponent: return "α = " + format_float(s.exponent);
        case Compare::BlinnExponent: return "α′ = " + format_float(blinn_exponent(s));
        case Compare::Ka: return "ka = " + format_float(s.material.ka);
        case Compare::Kd: return "kd = " + format_float(s.material.kd);
        case Compare::Ks: return "ks = " + format_float(s.material.ks);
    }
    return "";
}

}  // namespace shadelab
