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
