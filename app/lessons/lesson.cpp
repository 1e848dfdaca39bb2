#include "lessons/lesson.h"

#include "core/params.h"
#include "lessons/lesson_paths.h"

#include <stdexcept>

namespace shadelab {

LabState apply_step(const LabState& base, const Lesson& lesson, std::size_t step) {
    const Step& s = lesson.steps.at(step);
    LabState state = base;
    for (const Assignment& a : s.state) {
        if (auto error = apply_assignment(state, a.key + "=" + a.value))
            throw std::invalid_argument("step " + std::to_string(step + 1) + ": " + *error);
        if (a.key == "mesh") state.mesh = resolve_lesson_mesh(lesson.source, state.mesh);
    }
    if (s.pick) state.pick = Pick{true, *s.pick};
    return state;
}

}  // namespace shadelab
