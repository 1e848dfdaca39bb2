// State files and --set values (core/params.h): any text is read without a crash, every message
// is one safe line, a state that validates gives a finite lighting frame (no NaN reaches a
// pixel), and the state's own format reads back exactly.
#include "core/params.h"
#include "core/spaces.h"
#include "fuzz_check.h"

#include <algorithm>
#include <cmath>

using namespace shadelab;
using namespace shadelab::fuzz;

namespace {

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}
bool finite(const glm::mat3& m) { return finite(glm::mat4(m)); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = as_text(data, size);

    LabState state;
    require_messages(apply_state_text(state, text, "fuzz.state"));
    const std::vector<std::string> invalid = validate(state);
    require_messages(invalid);
    if (invalid.empty()) {
        const LightingFrame frame = make_lighting_frame(state, 4.0f / 3.0f);
        const bool lights_finite = std::all_of(frame.lights.begin(), frame.lights.end(), [](const FrameLight& light) {
            return finite(glm::vec3(light.position)) && std::isfinite(light.position.w) && finite(light.color);
        });
        require(finite(frame.point_to_space) && finite(frame.normal_to_space) && finite(frame.eye) &&
                    finite(frame.view_dir) && lights_finite,
                "a valid state gives a finite lighting frame", format_state(state));
    }

    const std::string saved = format_state(state);
    LabState again;
    require(apply_state_text(again, saved, "saved.state").empty(), "format_state's text reads back", saved);
    require(format_state(again) == saved, "format_state's text reads back exactly", saved);

    LabState set;  // the whole input as one --set value
    if (auto error = apply_assignment(set, text)) require_message(*error);
    return 0;
}
