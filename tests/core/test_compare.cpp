// The compare view's halves (core/compare.h), its divider with a lens, and its keys (core/params.h).
#include "core/compare.h"
#include "core/framing.h"
#include "core/params.h"
#include "core/transforms.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(Compare, OffBothHalvesAreTheState) {
    LabState s;
    s.compare.left.lighting = Lighting::BlinnPhong;
    EXPECT_EQ(half_state(s, Half::Left), s);
    EXPECT_EQ(half_state(s, Half::Right), s);
}

TEST(Compare, TheLeftHalfTakesOnlyTheComparedParameter) {
    LabState s;
    s.compare.what = Compare::Exponent;
    s.compare.left.exponent = 8;
    s.compare.left.shading = Shading::Flat;  // not compared: no effect
    const LabState left = half_state(s, Half::Left), right = half_state(s, Half::Right);
    EXPECT_EQ(left.exponent, 8.0f);
    EXPECT_EQ(left.shading, s.shading);
    EXPECT_EQ(right.exponent, s.exponent);
    EXPECT_EQ(left.compare.what, Compare::Off) << "a half is an ordinary state";
    LabState expected = s;
    expected.compare.what = Compare::Off;
    EXPECT_EQ(right, expected);
    expected.exponent = 8;
    EXPECT_EQ(left, expected);
}

TEST(Compare, LightingComparesTheModelsWithTheirOwnExponents) {
    LabState s;
    ASSERT_TRUE(!apply_assignment(s, "compare.what=lighting"));
    ASSERT_TRUE(!apply_assignment(s, "compare.left.lighting=blinn-phong"));
    ASSERT_TRUE(!apply_assignment(s, "compare.left.blinn_exponent=128"));
    ASSERT_TRUE(!apply_assignment(s, "exponent=32"));
    const LabState left = half_state(s, Half::Left);
    EXPECT_EQ(left.lighting, Lighting::BlinnPhong);
    EXPECT_EQ(left.blinn_exponent, 128.0f);
    EXPECT_EQ(half_state(s, Half::Right).lighting, Lighting::Phong);
    EXPECT_EQ(half_caption(s, Half::Left), "Blinn-Phong, α′ = 128");
    EXPECT_EQ(half_caption(s, Half::Right), "Phong, α = 32");
}

TEST(Compare, EveryComparisonHasItsKeyAndALeftValueThatDiffersByDefault) {
    for (int i = 1; i < kComparisons; ++i) {
        LabState s;
        const std::string key = compared_key(Compare(i));
        ASSERT_FALSE(apply_assignment(s, "compare.what=" + key)) << key;
        EXPECT_EQ(s.compare.what, Compare(i));
        const Param* left = find_param("compare.left." + key);
        ASSERT_TRUE(left) << key;
        EXPECT_EQ(left->accepted(), find_param(key)->accepted()) << key;
        if (s.compare.what == Compare::NormalTransform) {  // M⁻ᵀ on the left, as the split view had it
            EXPECT_EQ(left->format(s), "inverse-transpose");
            continue;
        }
        EXPECT_NE(half_state(s, Half::Left), half_state(s, Half::Right)) << key;
        EXPECT_NE(half_caption(s, Half::Left), half_caption(s, Half::Right)) << key;
    }
}

TEST(Compare, TheSplitViewsOldKeysSayWhatTheyAreNow) {
    LabState s;
    EXPECT_EQ(
        apply_assignment(s, "show.split=on").value(),
        "unknown key 'show.split' (the split view is one case of the compare view now: "
        "compare.what=normal_transform, with M⁻ᵀ on the left (compare.left.normal_transform) and normal_transform "
        "on the right)");
    EXPECT_EQ(apply_assignment(s, "show.split_position=0.3").value(),
              "unknown key 'show.split_position' (it is compare.divider now)");
    EXPECT_EQ(apply_assignment(s, "compare.what=split").value(),
              "compare.what: 'split' is not accepted: expected one of off, shading, lighting, viewer, space, "
              "normal_transform, exponent, blinn_exponent, material.ka, material.kd, material.ks");
    EXPECT_EQ(apply_assignment(s, "compare=lighting").value(),
              "unknown key 'compare' (the compare view's keys all start with compare.: compare.what picks what the "
              "halves differ in)");
}

TEST(Compare, APointIsInTheHalfItIsDrawnIn) {
    LabState s;
    const glm::ivec2 view{400, 300};
    const glm::vec3 left_point{-0.5f, 0.0f, 0.8f}, right_point{0.5f, 0.0f, 0.8f};
    EXPECT_EQ(half_at(s, left_point, view), Half::Right) << "without the compare view all is the right half";
    s.compare.what = Compare::Lighting;
    EXPECT_EQ(half_at(s, left_point, view), Half::Left);
    EXPECT_EQ(half_at(s, right_point, view), Half::Right);
    s.compare.divider = 0.9f;  // x = 0.5 is drawn left of 0.9 of the width
    EXPECT_EQ(half_at(s, right_point, view), Half::Left);
    s.rotate = {0, 180, 0};  // turned about y: the point at x = -0.5 comes to the right
    s.compare.divider = 0.5f;
    EXPECT_EQ(half_at(s, left_point, view), Half::Right);
}

// A lens widens the view about its centre: a point beside an off-centre divider moves towards the
// middle, and the divider drawn with it, so the point stays on the side half_at names.
TEST(Compare, TheLensMovesTheDividerWithThePoints) {
    LabState s;
    s.compare.what = Compare::Lighting;
    s.compare.divider = 0.3f;
    const float aspect = 4.0f / 3.0f;
    const Camera viewer = with_lens(s.camera, 0.5f);
    EXPECT_FLOAT_EQ(drawn_divider(s, s.camera, aspect), 0.3f) << "without a lens it is where the state says";
    EXPECT_FLOAT_EQ(drawn_divider(s, viewer, aspect), 0.4f);
    EXPECT_FLOAT_EQ(divider_drawn_at(s, viewer, aspect, 0.4f), 0.3f) << "a drag to it puts it back";
    EXPECT_EQ(divider_drawn_at(s, viewer, aspect, 0.1f), 0.0f) << "the camera's picture ends at 0.25";
    const glm::mat4 view_projection = projection_matrix(viewer, aspect) * view_matrix(viewer) * model_matrix(s);
    for (float x : {-0.515f, -0.466f}) {  // at 0.29 and 0.31 of the camera's own view
        const glm::vec3 point{x, 0.0f, 0.78f};
        const glm::vec4 clip = view_projection * glm::vec4(point, 1.0f);
        const float drawn = clip.x / clip.w * 0.5f + 0.5f;  // where the lens draws it, a fraction of the width
        const Half side = drawn < drawn_divider(s, viewer, aspect) ? Half::Left : Half::Right;
        EXPECT_EQ(half_at(s, point, {400, 300}), side) << "x = " << x << " drawn at " << drawn;
    }
}
