// The compare view's halves and bands (core/compare.h), its divider with a lens, and its keys (core/params.h).
#include "core/compare.h"
#include "core/framing.h"
#include "core/params.h"
#include "core/transforms.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <set>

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
    EXPECT_EQ(band_at(s, left_point, view), 0) << "without the compare view all is the one band";
    s.compare.what = Compare::Lighting;
    EXPECT_EQ(band_at(s, left_point, view), 0);
    EXPECT_EQ(band_at(s, right_point, view), 1);
    s.compare.divider = 0.9f;  // x = 0.5 is drawn left of 0.9 of the width
    EXPECT_EQ(band_at(s, right_point, view), 0);
    s.rotate = {0, 180, 0};  // turned about y: the point at x = -0.5 comes to the right
    s.compare.divider = 0.5f;
    EXPECT_EQ(band_at(s, left_point, view), 1);
}

// A lens widens the view about its centre: a point beside an off-centre divider moves towards the
// middle, and the divider drawn with it, so the point stays on the side band_at names.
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
        const int side = drawn < drawn_divider(s, viewer, aspect) ? 0 : 1;
        EXPECT_EQ(band_at(s, point, {400, 300}), side) << "x = " << x << " drawn at " << drawn;
    }
}

// The view is a row of bands: one with the compare view off, the two halves, or the shading in
// three bands (compare.three), flat, Gouraud and Phong at the thirds, whatever the state's own
// shading, compare.left.shading and the divider say.
TEST(Compare, TheHalvesAreTheFirstAndLastOfTheBands) {
    LabState s;
    EXPECT_EQ(band_count(s), 1);
    EXPECT_EQ(band_state(s, 0), s);
    EXPECT_TRUE(band_edges(s).empty());
    s.compare.what = Compare::Kd;
    s.compare.divider = 0.3f;
    EXPECT_EQ(band_count(s), 2);
    EXPECT_EQ(band_state(s, 0), half_state(s, Half::Left));
    EXPECT_EQ(band_state(s, 1), half_state(s, Half::Right));
    EXPECT_EQ(band_edges(s), std::vector<float>{0.3f});
    s.compare.three = true;  // only the shading has three bands (and validate refuses this state)
    EXPECT_EQ(band_count(s), 2);
    EXPECT_EQ(band_caption(s, 0), "kd = 0.35");
    EXPECT_EQ(short_band_caption(s, 0), "kd = 0.35") << "two halves have no shorter caption";
}

TEST(Compare, TheShadingInThreeBandsIsFlatGouraudAndPhong) {
    LabState s;
    s.compare.what = Compare::Shading;
    s.compare.three = true;
    s.shading = Shading::Flat;
    s.compare.left.shading = Shading::Phong;
    s.compare.divider = 0.8f;
    ASSERT_EQ(band_count(s), 3);
    const Shading expected[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};
    const char* const captions[] = {"flat shading", "Gouraud shading", "Phong shading"};
    const char* const short_captions[] = {"flat", "Gouraud", "Phong"};
    for (int band = 0; band < 3; ++band) {
        LabState own = s;
        own.compare.what = Compare::Off;
        own.shading = expected[band];
        EXPECT_EQ(band_state(s, band), own) << band;
        EXPECT_EQ(band_caption(s, band), captions[band]);
        EXPECT_EQ(short_band_caption(s, band), short_captions[band]);
    }
    EXPECT_EQ(band_edges(s), (std::vector<float>{1.0f / 3.0f, 2.0f / 3.0f}));
    EXPECT_EQ(half_state(s, Half::Left), band_state(s, 0));
    EXPECT_EQ(half_state(s, Half::Right), band_state(s, 2));
}

// A point is in the band its projection falls in: the default camera looks at the origin, so the
// sphere's centre is in the middle third, and points a little left and right of it beyond the thirds.
TEST(Compare, APointIsInTheBandItIsDrawnIn) {
    LabState s;
    s.compare.what = Compare::Shading;
    s.compare.three = true;
    const glm::ivec2 view{900, 600};
    EXPECT_EQ(band_at(s, {0.0f, 0.0f, 1.0f}, view), 1);
    EXPECT_EQ(band_at(s, {-0.9f, 0.0f, 0.44f}, view), 0);
    EXPECT_EQ(band_at(s, {0.9f, 0.0f, 0.44f}, view), 2);
}

// The thirds are places in the camera's picture, as the divider is: a lens draws them nearer the
// centre, and a point either side of the first third stays in the band band_at names.
TEST(Compare, TheLensMovesTheThirdsWithThePoints) {
    LabState s;
    s.compare.what = Compare::Shading;
    s.compare.three = true;
    const float aspect = 4.0f / 3.0f;
    const Camera viewer = with_lens(s.camera, 0.5f);
    const std::vector<float> drawn_edges = drawn_band_edges(s, viewer, aspect);
    ASSERT_EQ(drawn_edges.size(), 2u);
    EXPECT_FLOAT_EQ(drawn_edges[0], 0.5f - 1.0f / 12.0f);
    EXPECT_FLOAT_EQ(drawn_edges[1], 0.5f + 1.0f / 12.0f);
    const glm::mat4 view_projection = projection_matrix(viewer, aspect) * view_matrix(viewer) * model_matrix(s);
    std::set<int> seen;
    for (float x = -0.6f; x <= 0.6f; x += 0.01f) {
        const glm::vec3 point{x, 0.0f, std::sqrt(1.0f - x * x)};
        const glm::vec4 clip = view_projection * glm::vec4(point, 1.0f);
        const float drawn = clip.x / clip.w * 0.5f + 0.5f;  // where the lens draws it, a fraction of the width
        const int band = int(
            std::count_if(drawn_edges.begin(), drawn_edges.end(), [&](float e) { return e <= drawn; }));
        EXPECT_EQ(band_at(s, point, {400, 300}), band) << "x = " << x << " drawn at " << drawn;
        seen.insert(band);
    }
    EXPECT_EQ(seen.size(), 3u) << "the points do not cross both thirds";
}

TEST(Compare, ThreeBandsAreForTheShadingOnly) {
    LabState s;
    EXPECT_FALSE(apply_assignment(s, "compare.three=on"));
    EXPECT_TRUE(validate(s).empty()) << "with the compare view off it waits for D";
    EXPECT_FALSE(apply_assignment(s, "compare.what=shading"));
    EXPECT_TRUE(validate(s).empty());
    EXPECT_EQ(find_param("compare.three")->format(s), "on");
    LabState read_back;
    EXPECT_TRUE(apply_state_text(read_back, format_state(s), "saved.state").empty());
    EXPECT_EQ(read_back, s) << "a state file keeps the three bands";
    EXPECT_FALSE(apply_assignment(s, "compare.what=exponent"));
    EXPECT_EQ(validate(s), std::vector<std::string>{
                               "compare.three=on needs compare.what=shading (it is exponent): only the shading is "
                               "compared in three bands"});
}
