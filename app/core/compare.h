// The compare view: two halves of the view that differ in one parameter (LabState::compare).
// The right half is the state as it is; the left half is the state with the compared parameter
// taken from compare.left. Everything that draws or reads out a half works on half_state(), an
// ordinary LabState with the compare view off, so a half is lit, picked and checked exactly as a
// whole view would be. Underneath, the view is a row of bands numbered from the left: one with the
// compare view off, the two halves (the left half is the first band, the right half the last), or,
// for the shading with compare.three, three bands: flat, Gouraud and Phong.
#pragma once
#include "core/lab_state.h"

#include <string>
#include <vector>

namespace shadelab {

enum class Half { Left, Right };

constexpr int kComparisons = int(Compare::Ks) + 1;  // the values of Compare, Off included

// The number of bands: 1 with the compare view off, 3 for the shading with compare.three, else 2.
int band_count(const LabState& state);
// The state one band shows (compare.what = Off in it). With the compare view off, band 0 is the state.
LabState band_state(const LabState& state, int band);
// The band of a half: the first for the left, the last for the right.
int band_of_half(const LabState& state, Half half);
// The state one half shows (compare.what = Off in it). With the compare view off, both are the state.
LabState half_state(const LabState& state, Half half);

// Where the bands meet, left to right, as fractions of the width of the camera's own picture: the
// divider between two halves, the thirds for three bands, nothing with the compare view off.
std::vector<float> band_edges(const LabState& state);

// The band a point of the model (object coordinates) is drawn in, in a view of view_size: where its
// projection falls among band_edges in the picture of the state's own camera (the last band behind
// the eye, where no band draws it). A lens moves the point and the edges alike (drawn_band_edges).
int band_at(const LabState& state, glm::vec3 object_point, glm::ivec2 view_size);

// Where the divider is drawn, as a fraction of the view's width from its left edge, when the view
// is drawn from viewer. compare.divider is a place in the picture of the state's own camera; a
// lens that widens viewer's field of view (core/framing.h) moves every point of that picture
// towards the centre by its factor, and the divider with them.
float drawn_divider(const LabState& state, const Camera& viewer, float aspect);
// The compare.divider that is drawn at fraction x of the view's width (drawn_divider's inverse,
// within 0..1): where a drag puts it.
float divider_drawn_at(const LabState& state, const Camera& viewer, float aspect, float x);
// band_edges as they are drawn from viewer, moved by the lens as the divider is.
std::vector<float> drawn_band_edges(const LabState& state, const Camera& viewer, float aspect);

// The compared parameter's key ("lighting", "material.ks"), or "" for Off; compare.left.KEY is its
// left value.
std::string compared_key(Compare what);

// What a band shows of the compared parameter, for its caption: "Blinn-Phong, α′ = 32", "α = 8",
// "M⁻ᵀ", "clip space", "Gouraud shading"; half_caption is that of the half's band.
std::string band_caption(const LabState& state, int band);
// The same, shorter where it can be, for a narrow band or a column: the three shading bands' models
// alone ("flat", "Gouraud", "Phong"), else band_caption.
std::string short_band_caption(const LabState& state, int band);
std::string half_caption(const LabState& state, Half half);

}  // namespace shadelab
