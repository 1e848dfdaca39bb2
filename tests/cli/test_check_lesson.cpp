// `shadelab check-lesson`: good lessons pass, bad ones get their errors with file and line, exit 2.
#include "cli/cli_fixture.h"

#include <gtest/gtest.h>

namespace shadelab::test {

TEST_F(CliTest, CheckLessonAcceptsAGoodLesson) {
    const auto r = shadelab({"check-lesson", std::string(SHADELAB_TEST_DATA) + "/lessons/good/blinn_phong.toml"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(": ok, "), std::string::npos) << r.out;
}

TEST_F(CliTest, CheckLessonNamesFileAndLineAndExitsTwo) {
    const std::string bad = std::string(SHADELAB_TEST_DATA) + "/lessons/bad/several_errors.toml";
    const auto r = shadelab({"check-lesson", bad});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err.rfind(bad + ":", 0), 0u) << r.err;
    EXPECT_GT(split_lines(r.err).size(), 1u) << "every problem on its own line";
}

TEST_F(CliTest, CheckLessonNeedsAFile) {
    EXPECT_BAD_INPUT(shadelab({"check-lesson"}), "name at least one lesson file");
}

}  // namespace shadelab::test

namespace shadelab::test {

TEST_F(CliTest, StateFromALessonStepRendersItsState) {
    const std::string lesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/06-normal-matrix.toml";
    const auto r = shadelab({"render", "--state", lesson, "--step", "2", "--size", "64x48", "--pick", "32,24",
                             "--report", "r.json", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string report = read_file(path("r.json"));
    EXPECT_NE(report.find("\"hit\""), std::string::npos);
    EXPECT_EQ(outputs(), (std::set<std::string>{"a.png", "r.json"}));
}

TEST_F(CliTest, AStepBeyondTheLessonIsRefused) {
    const std::string lesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/06-normal-matrix.toml";
    EXPECT_BAD_INPUT(shadelab({"render", "--state", lesson, "--step", "99", "--out", "a.png"}),
                     "--step 99 is not accepted: " + lesson + " has steps 1 to ");
}

}  // namespace shadelab::test

namespace shadelab::test {

const std::string kClaims = std::string(SHADELAB_TEST_DATA) + "/lessons/claims/";

// A claim is judged in its own step's state and pick: a false one is named with its place in the
// file and the value the lab shows, and one on a readout key with nothing picked cannot hold.
TEST_F(CliTest, CheckLessonReportsEachFalseClaimWithItsPlaceAndValue) {
    const std::string lesson = kClaims + "false_claim.toml";
    EXPECT_BAD_INPUT(shadelab({"check-lesson", lesson}),
                     lesson + ":15:1: claim readout.n_dot_l 0.89..0.91 is false: it is 0.298",
                     lesson + ":24:1: claim readout.n_dot_l <= 1 is false: it is undefined (nothing picked)");
}

// In a compare view the readout a claim is judged against is that of the half the pick is in.
TEST_F(CliTest, CheckLessonJudgesAClaimInThePicksHalfOfACompareView) {
    const auto r = shadelab({"check-lesson", kClaims + "compare_claims.toml"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(": ok, 2 steps, 2 claims"), std::string::npos) << r.out;
}

// readout.left.KEY and readout.right.KEY read each half at the pick, wherever the pick is: swapping
// the halves' spaces makes the claims false, and without the compare view there are no halves.
TEST_F(CliTest, CheckLessonJudgesClaimsOnEachHalf) {
    const auto r = shadelab({"check-lesson", kClaims + "half_claims.toml"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(": ok, 1 steps, 3 claims"), std::string::npos) << r.out;

    std::string swapped = read_file(kClaims + "half_claims.toml");
    swapped.replace(swapped.find("compare.left.space = \"object\""), 29,
                    "compare.left.space = \"eye\"\nspace = \"object\"");
    const std::filesystem::path lesson = write_input("swapped.toml", swapped);
    EXPECT_BAD_INPUT(shadelab({"check-lesson", lesson.string()}),
                     lesson.string() + ":17:1: claim readout.left.p_z 0.79..0.81 is false: it is -2.2",
                     lesson.string() + ":22:1: claim readout.right.p_z -2.21..-2.19 is false: it is 0.799",
                     lesson.string() + ":27:1: claim readout.left.products_per_vertex 1..1 is false: it is 3");

    std::string off = read_file(kClaims + "half_claims.toml");
    off.replace(off.find("compare.what = \"space\""), 22, "compare.what = \"off\"");
    const std::filesystem::path plain = write_input("off.toml", off);
    const std::string no_half = " is false: it is undefined (the compare view is off, so there is no ";
    EXPECT_BAD_INPUT(shadelab({"check-lesson", plain.string()}),
                     plain.string() + ":16:1: claim readout.left.p_z 0.79..0.81" + no_half + "left half)",
                     plain.string() + ":21:1: claim readout.right.p_z -2.21..-2.19" + no_half + "right half)",
                     plain.string() + ":26:1: claim readout.left.products_per_vertex 1..1" + no_half + "left half)");
}

TEST_F(CliTest, CheckLessonJudgesTheGpuPixelWithGl) {
    const auto r = shadelab({"check-lesson", kClaims + "gpu_claims.toml"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(": ok, 1 steps, 2 claims"), std::string::npos) << r.out;
    std::string lit = read_file(kClaims + "gpu_claims.toml");
    lit.replace(lit.find("material.kd = 0"), 15, "material.kd = 1");  // kd·(n·l)·C: red 0.298·0.85
    const std::filesystem::path lesson = write_input("lit.toml", lit);
    EXPECT_BAD_INPUT(shadelab({"check-lesson", lesson.string()}),
                     lesson.string() + ":16:1: claim readout.pixel_r <= 0.01 is false: it is 0.25",
                     lesson.string() + ":20:1: claim readout.color_g <= 0.01 is false: it is 0.1");
}

// Without a frame drawn with GL the GPU's pixel cannot be judged: that is said, with why, and the
// exit status is 1; the claims on the CPU's numbers are still judged.
TEST_F(CliTest, CheckLessonWithoutGlSaysSoAndStillJudgesTheCpuClaims) {
    const std::string no_shaders = "SHADELAB_SHADERS=" + path("no-shaders").string();
    const auto gpu = run_process("/usr/bin/env",
                                 {no_shaders, SHADELAB_EXE, "check-lesson", kClaims + "gpu_claims.toml"}, dir());
    EXPECT_EQ(gpu.exit_code, 1) << gpu.err;
    EXPECT_NE(gpu.err.find("1 claims on the GPU's pixel (readout.pixel_r, _g, _b) were not judged"), std::string::npos)
        << gpu.err;
    const auto cpu = run_process("/usr/bin/env",
                                 {no_shaders, SHADELAB_EXE, "check-lesson", kClaims + "false_claim.toml"}, dir());
    EXPECT_EQ(cpu.exit_code, 2) << cpu.err;
    EXPECT_NE(cpu.err.find("claim readout.n_dot_l 0.89..0.91 is false"), std::string::npos) << cpu.err;
}

// Every shipped lesson's claims hold (and every lesson validates), as `check-lesson` judges them.
TEST_F(CliTest, EveryShippedLessonsClaimsHold) {
    std::vector<std::string> args{"check-lesson"};
    for (const auto& entry : std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/lessons"))
        if (entry.path().extension() == ".toml") args.push_back(entry.path().string());
    ASSERT_GT(args.size(), 1u);
    const auto r = shadelab(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
}

}  // namespace shadelab::test
