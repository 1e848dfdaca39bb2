// `shadelab render --set`: unknown keys, out-of-range values and wrong forms are refused with exit 2.
#include "cli/cli_fixture.h"

namespace shadelab::test {
namespace {

using SetErrors = CliTest;

TEST_F(SetErrors, UnknownKeyIsNamed) {
    const auto r = shadelab({"render", "--set", "colour=1", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: --set unknown key 'colour' (see `shadelab params` for the accepted keys)");
}

TEST_F(SetErrors, ValueOutOfRangeNamesTheRange) {
    const auto r = shadelab({"render", "--set", "exponent=0", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: --set exponent: '0' is not accepted: expected a number in [1, 2048]");
}

TEST_F(SetErrors, VectorWithTwoComponentsIsRefused) {
    const auto r = shadelab({"render", "--set", "scale=1,2", "--out", "a.png"});
    EXPECT_BAD_INPUT(
        r, "shadelab render: --set scale: '1,2' is not accepted: expected three numbers x,y,z, each in [-10, 10]");
}

TEST_F(SetErrors, MisspelledChoiceListsTheChoices) {
    const auto r = shadelab({"render", "--set", "shading=gourad", "--out", "a.png"});
    EXPECT_BAD_INPUT(r,
                     "shadelab render: --set shading: 'gourad' is not accepted: expected one of flat, gouraud, phong");
}

TEST_F(SetErrors, AssignmentWithoutEqualsIsRefused) {
    const auto r = shadelab({"render", "--set", "exponent", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "--set 'exponent' is not KEY=VALUE");
}

TEST_F(SetErrors, SetWithoutValueIsRefused) {
    const auto r = shadelab({"render", "--out", "a.png", "--set"});
    EXPECT_BAD_INPUT(r, "shadelab render: --set needs a value");
}

TEST_F(SetErrors, EveryProblemGetsItsOwnLine) {
    const auto r = shadelab({"render", "--set", "colour=1", "--set", "exponent=0", "--set", "scale=1,2", "--set",
                             "shading=gourad", "--size", "abc"});
    EXPECT_BAD_INPUT(r, "--size 'abc' is not accepted", "unknown key 'colour'", "exponent: '0'", "scale: '1,2'",
                     "shading: 'gourad'", "render needs --out FILE.png");
}

TEST_F(SetErrors, RelationBetweenParametersIsChecked) {
    const auto r = shadelab({"render", "--set", "camera.near=50", "--set", "camera.far=10", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: camera.near (50) must be less than camera.far (10)");
}

TEST_F(SetErrors, ThreeBandsAreForTheShadingOnly) {
    const auto r = shadelab(
        {"render", "--set", "compare.what=material.kd", "--set", "compare.three=on", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: compare.three=on needs compare.what=shading (it is material.kd): only the "
                        "shading is compared in three bands");
}

TEST_F(SetErrors, TheOneLightsOldKeysNameTheirNewOnes) {
    const auto r = shadelab({"render", "--set", "light.position=1,1,1", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: --set unknown key 'light.position' (the lights are numbered since there can "
                        "be 4: it is light1.position now, and light2 .. light4 are the others)");
}

TEST_F(SetErrors, TheSelectedLightMustShine) {
    const auto r = shadelab({"render", "--set", "light.selected=3", "--set", "lights=2", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: light.selected (3) must be at most lights (2)");
}

}  // namespace
}  // namespace shadelab::test
