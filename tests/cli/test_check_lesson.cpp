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
    const std::string lesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/09-normal-matrix.toml";
    const auto r = shadelab({"render", "--state", lesson, "--step", "2", "--size", "64x48", "--pick", "32,24",
                             "--report", "r.json", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string report = read_file(path("r.json"));
    EXPECT_NE(report.find("\"hit\""), std::string::npos);
    EXPECT_EQ(outputs(), (std::set<std::string>{"a.png", "r.json"}));
}

TEST_F(CliTest, AStepBeyondTheLessonIsRefused) {
    const std::string lesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/09-normal-matrix.toml";
    EXPECT_BAD_INPUT(shadelab({"render", "--state", lesson, "--step", "99", "--out", "a.png"}),
                     "--step 99 is not accepted: " + lesson + " has steps 1 to ");
}

}  // namespace shadelab::test
