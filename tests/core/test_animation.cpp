// The frames of a recording: an orbit once round the target, a sweep from one end to the other
// (linear or logarithmic), a toggle between two values; and every way of asking for one wrongly.
#include "core/animation.h"

#include "core/params.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace shadelab;

namespace {

Animation sweep(const std::string& text, bool logarithmic = false) {
    std::string error;
    const auto a = parse_sweep(text, logarithmic, error);
    EXPECT_TRUE(a) << error;
    return a.value_or(Animation{});
}

std::string sweep_error(const std::string& text, bool logarithmic = false) {
    std::string error;
    EXPECT_FALSE(parse_sweep(text, logarithmic, error)) << text;
    return error;
}

std::string toggle_error(const std::string& text) {
    std::string error;
    EXPECT_FALSE(parse_toggle(text, error)) << text;
    return error;
}

}  // namespace

TEST(Animation, AnOrbitTurnsOnceAndComesBackToTheStart) {
    const LabState base;
    Animation orbit;
    const float distance = glm::length(base.camera.eye - base.camera.target);
    const LabState quarter = animation_frame(base, orbit, 1, 4);
    EXPECT_NEAR(glm::length(quarter.camera.eye - quarter.camera.target), distance, 1e-5f);
    EXPECT_NEAR(quarter.camera.eye.x, distance, 1e-5f);  // from +z, a quarter turn about y: +x
    EXPECT_NEAR(quarter.camera.eye.z, 0.0f, 1e-5f);
    const LabState start = animation_frame(base, orbit, 0, 4);
    EXPECT_NEAR(glm::distance(start.camera.eye, base.camera.eye), 0.0f, 1e-5f);
}

TEST(Animation, ALinearSweepRunsFromOneEndToTheOther) {
    const Animation a = sweep("blinn_exponent=1..256");
    EXPECT_EQ(animation_frame(LabState{}, a, 0, 5).blinn_exponent, 1.0f);
    EXPECT_EQ(animation_frame(LabState{}, a, 2, 5).blinn_exponent, 128.5f);
    EXPECT_EQ(animation_frame(LabState{}, a, 4, 5).blinn_exponent, 256.0f);
}

TEST(Animation, ALogarithmicSweepDoublesInEvenSteps) {
    const Animation a = sweep("blinn_exponent=1..256", true);
    for (int i = 0; i < 9; ++i)  // 1, 2, 4, ... 256: 2^i
        EXPECT_NEAR(animation_frame(LabState{}, a, i, 9).blinn_exponent, std::pow(2.0f, float(i)),
                    1e-3f * float(1 << i));
}

TEST(Animation, AVectorSweepsEveryComponentAndAnIntegerRounds) {
    const Animation scale = sweep("scale=1..0.3");
    EXPECT_EQ(animation_frame(LabState{}, scale, 1, 2).scale, glm::vec3(0.3f));
    const Animation tessellation = sweep("tessellation=4..8");
    EXPECT_EQ(animation_frame(LabState{}, tessellation, 1, 3).tessellation, 6);
}

TEST(Animation, AToggleShowsAThenB) {
    std::string error;
    const auto a = parse_toggle("lighting=phong,blinn-phong", error);
    ASSERT_TRUE(a) << error;
    EXPECT_EQ(animation_frame(LabState{}, *a, 1, 4).lighting, Lighting::Phong);
    EXPECT_EQ(animation_frame(LabState{}, *a, 2, 4).lighting, Lighting::BlinnPhong);
    const auto colour = parse_toggle("light1.color=1,0,0,0,0,1", error);
    ASSERT_TRUE(colour) << error;
    EXPECT_EQ(animation_frame(LabState{}, *colour, 3, 4).lights[0].color, glm::vec3(0, 0, 1));
}

TEST(Animation, BadSweepsSayWhatIsAccepted) {
    EXPECT_EQ(sweep_error("blinn_exponnt=1..256"), "unknown key 'blinn_exponnt' (shadelab params lists them)");
    EXPECT_EQ(sweep_error("blinn_exponent=1..9000"),
              "the sweep's end 9000 is out of range for blinn_exponent: expected a number in [1, 8192]");
    EXPECT_NE(sweep_error("shading=1..2").find("cannot sweep 'shading': it is a choice (one of flat, gouraud, phong)"),
              std::string::npos);
    EXPECT_EQ(sweep_error("blinn_exponent=1-256"),
              "expected blinn_exponent=FROM..TO, two numbers (a number in [1, 8192])");
    EXPECT_EQ(sweep_error("blinn_exponent"), "expected KEY=FROM..TO, e.g. blinn_exponent=1..256");
    EXPECT_EQ(sweep_error("scale=-1..1", true), "--log needs both ends above 0 (a logarithm), not -1..1");
    EXPECT_EQ(sweep_error("blinn_exponent=4..4"), "the sweep's ends are both 4: nothing would change");
}

TEST(Animation, BadTogglesSayWhatIsAccepted) {
    EXPECT_EQ(toggle_error("lighting=phong"), "expected lighting=A,B, two values (one of phong, blinn-phong)");
    EXPECT_EQ(toggle_error("lighting=phong,blin"),
              "lighting 'blin' is not accepted: expected one of phong, blinn-phong");
    EXPECT_EQ(toggle_error("scale=1,1,1"),
              "expected scale=X,Y,Z,X,Y,Z (A then B), two values (three numbers x,y,z, each in [-10, 10])");
    EXPECT_EQ(toggle_error("lighting=phong,phong"), "both values are 'phong': nothing would change");
}
