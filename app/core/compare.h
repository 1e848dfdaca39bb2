// The compare view: two halves of the view that differ in one parameter (LabState::compare).
// The right half is the state as it is; the left half is the state with the compared parameter
// taken from compare.left. Everything that draws or reads out a half works on half_state(), an
// ordinary LabState with the compare view off, so a half is lit, picked and checked exactly as a
// whole view would be.
#pragma once
#include "core/lab_state.h"

#include <string>

namespace shadelab {

enum class Half { Left, Right };

inline Half other_half(Half half) { return half == Half::Left ? Half::Right : Half::Left; }

constexpr int kComparisons = int(Compare::Ks) + 1;  // the values of Compare, Off included

// The state one half shows (compare.what = Off in it). With the compare view off, both are the state.
LabState half_state(const LabState& state, Half half);

// The half a point of the model (object coordinates) is drawn in, in a view of view_size: which
// side of the divider it is on in the picture of the state's own camera (viewing_camera). A lens
// (drawn_divider) moves the point and the divider alike, so the window, headless runs and
// check-lesson find the same half with any lens.
Half half_at(const LabState& state, glm::vec3 object_point, glm::ivec2 view_size);

// Where the divider is drawn, as a fraction of the view's width from its left edge, when the view
// is drawn from viewer. compare.divider is a place in the picture of the state's own camera; a
// lens that widens viewer's field of view (core/framing.h) moves every point of that picture
// towards the centre by its factor, and the divider with them.
float drawn_divider(const LabState& state, const Camera& viewer, float aspect);
// The compare.divider that is drawn at fraction x of the view's width (drawn_divider's inverse,
// within 0..1): where a drag puts it.
float divider_drawn_at(const LabState& state, const Camera& viewer, float aspect, float x);

// The compared parameter's key ("lighting", "material.ks"), or "" for Off; compare.left.KEY is its
// left value.
std::string compared_key(Compare what);

// What a half shows of the compared parameter, for its caption: "Blinn-Phong, α′ = 32", "α = 8",
// "M⁻ᵀ", "clip space".
std::string half_caption(const LabState& state, Half half);

}  // namespace shadelab
