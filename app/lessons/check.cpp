#include "lessons/check.h"

#include "core/params.h"
#include "lessons/check_keys.h"

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace shadelab {

std::string RequirementResult::message() const { return key + " is " + value + ", needs " + needs; }

static std::string range_text(const Requirement& r) {
    if (r.min && r.max) return format_float(*r.min) + ".." + format_float(*r.max);
    if (r.min) return "at least " + format_float(*r.min);
    return "at most " + format_float(r.max.value_or(0.0f));
}

// A measured number as the student reads it in the panel: three decimals, no trailing zeros.
static std::string readable(float value) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(3) << value;
    std::string text = out.str();
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    return text == "-0" ? "0" : text;
}

static RequirementResult evaluate(const Requirement& r, const LabState& state, const PickReadouts& readouts) {
    const auto key = CheckKey::find(r.key);
    if (!key) throw std::invalid_argument("requirement on unknown key '" + r.key + "'");
    RequirementResult result{r.key, false, "undefined (" + key->undefined_reason(state, readouts) + ")",
                             r.equals ? *r.equals : range_text(r)};
    const auto text = key->current_text(state, readouts);
    if (!text) return result;
    result.value = *text;
    if (r.equals) {
        result.holds = *text == *r.equals;
    } else {
        const auto value = key->current_number(state, readouts);
        result.holds = value && (!r.min || *value >= *r.min) && (!r.max || *value <= *r.max);
        if (value) result.value = readable(*value);
    }
    return result;
}

CheckResult evaluate_task(const Task& task, const LabState& state, const PickReadouts& readouts) {
    CheckResult result{true, {}};
    for (const Requirement& r : task.requirements) {
        result.requirements.push_back(evaluate(r, state, readouts));
        result.passed = result.passed && result.requirements.back().holds;
    }
    return result;
}

QuestionResult evaluate_question(const Question& question, std::size_t answer) {
    const Answer& chosen = question.answers.at(answer);
    return {chosen.correct, chosen.explanation};
}

}  // namespace shadelab
