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

TEST_F(CliTest, ShotsOfTwoLessonsOfOneNameAreRefused) {
    // Two lessons named alike in two folders wrote the same PNGs: "14 shots", and 8 files left.
    const std::string lesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/08-clip-space.toml";
    make_input_folder("copy");
    write_input("copy/08-clip-space.toml", read_file(lesson));
    EXPECT_BAD_INPUT(
        shadelab({"shots", lesson, "copy/08-clip-space.toml", "--out-dir", "out"}),
        "shadelab shots: '" + lesson +
            "' and 'copy/08-clip-space.toml' would both write "
            "08-clip-space-step01.png and the shots after it (give lessons of different file names, or run "
            "shots once for each folder)");
    EXPECT_BAD_INPUT(shadelab({"shots", lesson, lesson, "--out-dir", "out"}),
                     "shadelab shots: '" + lesson + "' is given twice");
}

TEST_F(CliTest, ShotsWithoutAGlContextLeaveNoFolder) {
    // Mesa then offers at most OpenGL 2.1, so the 3.3 core context cannot be made.
    ASSERT_EQ(setenv("MESA_GL_VERSION_OVERRIDE", "2.1", 1), 0);
    const auto r = shadelab(
        {"shots", std::string(SHADELAB_SOURCE_DIR) + "/lessons/08-clip-space.toml", "--out-dir", "out/deeper"});
    unsetenv("MESA_GL_VERSION_OVERRIDE");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot create an OpenGL 3.3 core context"), std::string::npos) << r.err;
    EXPECT_EQ(outputs(), std::set<std::string>{});
}

TEST_F(CliTest, ShotsNeedLessonsAndAFolder) {
    EXPECT_BAD_INPUT(shadelab({"shots"}), "shots needs at least one lesson file", "shots needs --out-dir DIR");
}

}  // namespace shadelab::test
