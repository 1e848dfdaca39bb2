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

// The half a point of the model (object coordinates) is drawn in, in a view of view_size seen
// from the state's camera: where the pick's readout comes from without a drawn frame (check-lesson).
// The window's lens, which widens the view about its centre, can only move a point near an
// off-centre divider across it; the window decides on the frame it draws.
Half half_at(const LabState& state, glm::vec3 object_point, glm::ivec2 view_size);

// The compared parameter's key ("lighting", "material.ks"), or "" for Off; compare.left.KEY is its
// left value.
std::string compared_key(Compare what);

// What a half shows of the compared parameter, for its caption: "Blinn-Phong, α′ = 32", "α = 8",
// "M⁻ᵀ", "clip space".
std::string half_caption(const LabState& state, Half half);

}  // namespace shadelab
