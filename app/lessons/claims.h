// Judging a step's claims (lesson.h, lessons/FORMAT.md): each must hold in the step's own state
// and pick, in a view of kClaimViewSize. `shadelab check-lesson` makes the readouts (with GL when a
// claim is about the GPU's pixel) and reports every false claim with its place in the file.
#pragma once
#include "lessons/check_keys.h"
#include "lessons/lesson.h"

#include <optional>
#include <string>

namespace shadelab {

// The view claims are judged in: `shadelab render`'s default size. One size is fixed because
// clip-space numbers follow the view's aspect ratio (P holds it); other spaces do not depend on it.
inline constexpr glm::ivec2 kClaimViewSize{800, 600};

// "readout.n_dot_l 0.29..0.31", "readout.r_dot_v >= 0.97", "readout.h_length <= 0.9", "space = clip".
std::string claim_text(const Requirement& claim);

// Whether the claim is about the GPU's pixel, which only a frame drawn with GL has.
bool needs_gpu(const Claim& claim);

// nullopt when the claim holds; else "FILE:LINE:COLUMN: claim readout.n_dot_l 0.29..0.31 is false: it
// is -0.28" (FILE: the lesson's source). Throws std::invalid_argument for a key check_keys.h does
// not know (a parsed lesson has none).
std::optional<std::string> false_claim(const Lesson& lesson, const Claim& claim, const LabState& state,
                                       const PickReadouts& readouts);

}  // namespace shadelab
