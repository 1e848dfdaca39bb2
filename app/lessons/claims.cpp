#include "lessons/claims.h"

#include "core/params.h"
#include "lessons/check.h"
#include "lessons/check_keys.h"

namespace shadelab {

std::string claim_text(const Requirement& r) {
    if (r.equals) return r.key + " = " + *r.equals;
    if (r.min && r.max) return r.key + " " + format_float(*r.min) + ".." + format_float(*r.max);
    if (r.min) return r.key + " >= " + format_float(*r.min);
    return r.key + " <= " + format_float(r.max.value_or(0.0f));
}

bool needs_gpu(const Claim& claim) {
    const auto key = CheckKey::find(claim.requirement.key);
    return key && key->needs_gpu();
}

std::optional<std::string> false_claim(const Lesson& lesson, const Claim& claim, const LabState& state,
                                       const PickReadouts& readouts) {
    const CheckResult result = evaluate_task(Task{"", "", "", {claim.requirement}}, state, readouts);
    if (result.passed) return std::nullopt;
    return lesson.source.string() + ":" + std::to_string(claim.line) + ":" + std::to_string(claim.column) + ": claim " +
           claim_text(claim.requirement) + " is false: it is " + result.requirements.front().value;
}

}  // namespace shadelab
