// `shadelab shots`: every step of every lesson becomes a PNG; bad lessons write nothing.
#include "cli/cli_fixture.h"

#include <gtest/gtest.h>

namespace shadelab::test {

TEST_F(CliTest, ShotsRendersEveryStepOfEachLesson) {
    const std::string lessons = std::string(SHADELAB_SOURCE_DIR) + "/lessons/";
    const auto r = shadelab({"shots", lessons + "08-clip-space.toml", lessons + "02-phong-reflection.toml", "--out-dir",
                             "out", "--size", "64x48"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::set<std::string> expected{"out"};
    for (int i = 1; i <= 6; ++i) {
        expected.insert("out/08-clip-space-step0" + std::to_string(i) + ".png");
        expected.insert("out/02-phong-reflection-step0" + std::to_string(i) + ".png");
    }
    EXPECT_EQ(outputs(), expected);
    EXPECT_EQ(read_file(path("out/08-clip-space-step01.png")).substr(1, 3), "PNG");
    EXPECT_NE(r.out.find("12 shots of 2 lessons"), std::string::npos) << r.out;
}

TEST_F(CliTest, ShotsOfABadLessonWriteNothing) {
    const std::string bad = std::string(SHADELAB_TEST_DATA) + "/lessons/bad/several_errors.toml";
    const auto r = shadelab({"shots", bad, "--out-dir", "out"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(bad + ":"), std::string::npos) << r.err;
    EXPECT_EQ(outputs(), std::set<std::string>{});
}

TEST_F(CliTest, ShotsNeedLessonsAndAFolder) {
    EXPECT_BAD_INPUT(shadelab({"shots"}), "shots needs at least one lesson file", "shots needs --out-dir DIR");
}

}  // namespace shadelab::test
