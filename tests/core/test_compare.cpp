// The compare view's halves (core/compare.h) and its keys (core/params.h).
#include "core/compare.h"
#include "core/params.h"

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
