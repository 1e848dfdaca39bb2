// The surface's program variants (render/renderer.h): each of the lab's switches is a define of
// the variant, so that the compiler drops the side of its ?: that is not taken, while what a slider
// moves stays a uniform, so that dragging one never compiles a program.
#include "core/params.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

SurfaceVariant variant_of(const LabState& state) {
    const LightingFrame frame = make_lighting_frame(state, 1.5f);
    return surface_variant(state, frame, state.show.heatmap, normal_mapping(state, true));
}

}  // namespace

TEST(SurfaceVariants, EachSwitchIsADefineOfTheVariant) {
    struct Switch {
        std::vector<const char*> base;  // the state the switch is turned in
        const char* assignment;         // turns it
        const char* define;             // the line that the variant has then, and not before
    };
    for (const Switch& s : {
             Switch{{}, "lighting=blinn-phong", "#define LIGHTING 1\n"},
             Switch{{"lighting=blinn-phong"}, "mistake.unnormalized_halfway=on", "#define NORMALIZE_HALFWAY false\n"},
             Switch{{}, "space=clip", "#define DIVIDE_BY_W true\n"},
             Switch{{}, "viewer=infinite", "#define LOCAL_VIEWER false\n"},
             Switch{{}, "mistake.no_renormalize=on", "#define RENORMALIZE false\n"},
             Switch{{"normal_map=bumps"}, "mistake.map_without_tbn=on", "#define MAP_WITHOUT_TBN true\n"},
         }) {
        LabState before;
        for (const char* assignment : s.base) ASSERT_FALSE(apply_assignment(before, assignment)) << assignment;
        LabState after = before;
        ASSERT_FALSE(apply_assignment(after, s.assignment)) << s.assignment;
        EXPECT_EQ(surface_defines(variant_of(before)).find(s.define), std::string::npos) << s.assignment;
        EXPECT_NE(surface_defines(variant_of(after)).find(s.define), std::string::npos) << s.assignment;
    }
}

TEST(SurfaceVariants, NoSliderChangesTheVariant) {
    int moved = 0;
    for (const Param& p : params()) {
        if (p.type != ParamType::Float && p.type != ParamType::Vec3 && p.type != ParamType::Color) continue;
        for (const float t : {0.2f, 0.7f}) {  // two values inside the slider's range
            LabState state;
            const std::string value = format_float(p.min + t * (p.max - p.min));
            const std::string text = p.type == ParamType::Float ? value : value + "," + value + "," + value;
            ASSERT_FALSE(p.parse(state, text)) << p.name << "=" << text;
            if (!validate(state).empty()) continue;  // e.g. the eye on the target: not a state to draw
            EXPECT_EQ(surface_defines(variant_of(state)), surface_defines(variant_of(LabState{})))
                << p.name << "=" << text;
            ++moved;
        }
    }
    EXPECT_GT(moved, 20);
}
