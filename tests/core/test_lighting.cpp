// The lighting equation against values computed by hand.
#include "core/lighting.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {
LightingInputs inputs(Lighting model, float exponent) {
    LightingInputs in;
    in.model = model;
    in.exponent = exponent;
    in.material_color = {1.0f, 0.5f, 0.25f};
    in.ka = 0.1f;
    in.kd = 0.7f;
    in.ks = 0.5f;
    return in;
}
const float kRoot2 = std::sqrt(0.5f);
const glm::vec3 kN{0, 0, 1}, kL{kRoot2, 0, kRoot2}, kV{0, 0, 1}, kWhite{1, 1, 1};

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << "component " << i;
}
}  // namespace

TEST(Lighting, PhongTermsByHand) {
    // l at 45 degrees, v along n: r = 2(n.l)n - l = (-1/sqrt2, 0, 1/sqrt2), r.v = 1/sqrt2, S = 0.5 for alpha 2.
    const LightingTerms t = evaluate_lighting(inputs(Lighting::Phong, 2.0f), kWhite, kN, kL, kV);
    EXPECT_NEAR(t.n_dot_l, kRoot2, 1e-6f);
    expect_near(t.r, {-kRoot2, 0, kRoot2});
    EXPECT_NEAR(t.r_dot_v, kRoot2, 1e-6f);
    EXPECT_NEAR(t.specular_factor, 0.5f, 1e-6f);
    expect_near(t.ambient, {0.1f, 0.05f, 0.025f});
    expect_near(t.diffuse, {0.7f * kRoot2, 0.35f * kRoot2, 0.175f * kRoot2});
    expect_near(t.specular, {0.25f, 0.25f, 0.25f});
    expect_near(t.sum(),
                {0.1f + 0.7f * kRoot2 + 0.25f, 0.05f + 0.35f * kRoot2 + 0.25f, 0.025f + 0.175f * kRoot2 + 0.25f});
}

TEST(Lighting, BlinnPhongUsesTheNormalisedHalfway) {
    // h bisects l and v: 22.5 degrees from n, so n.h = cos(22.5 deg); S = cos^8.
    const LightingTerms t = evaluate_lighting(inputs(Lighting::BlinnPhong, 8.0f), kWhite, kN, kL, kV);
    const float cos22 = std::cos(glm::radians(22.5f));
    expect_near(t.h, {std::sin(glm::radians(22.5f)), 0, cos22});
    EXPECT_NEAR(t.n_dot_h, cos22, 1e-6f);
    EXPECT_NEAR(t.specular_factor, std::pow(cos22, 8.0f), 1e-6f);
    expect_near(t.specular, glm::vec3(0.5f * std::pow(cos22, 8.0f)));
}

TEST(Lighting, UnnormalisedHalfwayIsTheClassicMistake) {
    LightingInputs in = inputs(Lighting::BlinnPhong, 8.0f);
    in.normalize_halfway = false;
    const LightingTerms t = evaluate_lighting(in, kWhite, kN, kL, kV);
    expect_near(t.h, 0.5f * (kL + kV));
    EXPECT_LT(glm::length(t.h), 0.93f);  // |(l+v)/2| = cos(22.5 deg): too short, so too dim
    EXPECT_NEAR(t.specular_factor, std::pow(0.5f * (kRoot2 + 1.0f), 8.0f), 1e-6f);
}

TEST(Lighting, NoSpecularWhenTheLightIsBehind) {
    // n.l < 0 but r.v > 0: the [n.l > 0] factor must remove the highlight.
    const glm::vec3 l{0, 0, -1}, v{0, 0, -1};
    const LightingTerms t = evaluate_lighting(inputs(Lighting::Phong, 1.0f), kWhite, kN, l, v);
    EXPECT_GT(t.r_dot_v, 0.0f);
    EXPECT_EQ(t.specular, glm::vec3(0.0f));
    EXPECT_EQ(t.diffuse, glm::vec3(0.0f));
    expect_near(t.sum(), t.ambient);
}

TEST(Lighting, ColourIsClampedPerChannel) {
    LightingInputs in = inputs(Lighting::Phong, 1.0f);
    in.ka = in.kd = in.ks = 1.0f;
    const LightingTerms t = evaluate_lighting(in, kWhite, kN, kN, kV);
    expect_near(clamp_color(t.sum()), {1.0f, 1.0f, 1.0f});
    expect_near(t.ambient + t.diffuse + t.specular, {3.0f, 2.0f, 1.5f});
    expect_near(clamp_color({-0.5f, 0.25f, 7.0f}), {0.0f, 0.25f, 1.0f});
}

TEST(Lighting, ZeroVectorsGiveAmbientNotNaN) {
    const LightingTerms t = evaluate_lighting(inputs(Lighting::BlinnPhong, 64.0f), kWhite, glm::vec3(0), kL, kV);
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(std::isnan(t.sum()[i]));
    expect_near(t.sum(), t.ambient);
    EXPECT_EQ(safe_normalize(glm::vec3(0)), glm::vec3(0));
}

TEST(Lighting, InputsFollowTheState) {
    LabState s;
    s.lighting = Lighting::BlinnPhong;
    s.exponent = 10;
    s.blinn_exponent = 40;
    EXPECT_EQ(lighting_inputs(s).exponent, 40.0f);
    s.lighting = Lighting::Phong;
    EXPECT_EQ(lighting_inputs(s).exponent, 10.0f);
}

TEST(Lighting, EveryTermScalesWithTheLightsColour) {
    // Li multiplies the ambient, diffuse and specular terms alike (channel by channel).
    const LightingInputs in = inputs(Lighting::Phong, 2.0f);
    const glm::vec3 red{1.0f, 0.0f, 0.0f}, half{0.5f, 0.5f, 0.5f};
    const LightingTerms white = evaluate_lighting(in, kWhite, kN, kL, kV);
    const LightingTerms reddish = evaluate_lighting(in, red, kN, kL, kV);
    const LightingTerms dimmer = evaluate_lighting(in, half, kN, kL, kV);
    expect_near(reddish.sum(), {white.sum().x, 0.0f, 0.0f});
    expect_near(dimmer.ambient, 0.5f * white.ambient);
    expect_near(dimmer.diffuse, 0.5f * white.diffuse);
    expect_near(dimmer.specular, 0.5f * white.specular);
    EXPECT_EQ(dimmer.n_dot_l, white.n_dot_l);  // the geometry does not depend on the colour
}
