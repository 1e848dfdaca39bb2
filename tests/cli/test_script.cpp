// `shadelab script`: a bad script is reported line by line and runs nothing; failed expectations
// name their line and what differed while the script goes on; captures are PNGs of the script's
// size; a script never touches the student's progress.
#include "cli/cli_fixture.h"
#include "core/png_io.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace shadelab::test {

namespace {

const std::string kLessons = std::string(SHADELAB_SOURCE_DIR) + "/lessons/";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_F(CliTest, ScriptSyntaxErrorsNameTheirLinesAndRunNothing) {
    write_input("bad.script", "# a comment, then a blank line\n"
                              "\n"
                              "jump 3\n"
                              "set shadng=phong\n"
                              "capture fine.png\n"
                              "click 2000 10\n"
                              "key hyper\n"
                              "expect colour=red\n"
                              "expect blinn_exponent 160..100\n"
                              "size 640x480\n"
                              "drag 1 1 2 2 sideways\n"
                              "lesson missing.toml\n"
                              "capture picture.jpg\n");
    EXPECT_BAD_INPUT(
        shadelab({"script", "bad.script", "--out-dir", "out"}),
        "bad.script:3: unknown action 'jump' (accepted: size, lesson, set,", "bad.script:4: unknown key 'shadng'",
        "bad.script:6: click: pixel '2000 10' is not accepted: expected X Y with 0 <= X < 1280 and 0 <= Y < 800",
        "bad.script:7: key 'hyper' is not accepted (accepted: a..z, 0..9, tab,",
        "bad.script:8: expect: unknown key 'colour' (accepted: ",
        "bad.script:9: expect: 'blinn_exponent 160..100' is not accepted (expected MIN..MAX, two numbers with MIN <= "
        "MAX)",
        "bad.script:10: size must come before every other action",
        "bad.script:11: drag: 'sideways' is not accepted (drag X1 Y1 X2 Y2 [right|shift] [steps N])",
        "bad.script:12: lesson missing.toml cannot be used: ", "bad.script:13: capture 'picture.jpg' must end in .png");
}

TEST_F(CliTest, ScriptFailedExpectationsSayWhatDifferedAndTheScriptGoesOn) {
    write_input("s.script", "set shading=gouraud\n"
                            "expect shading=phong\n"
                            "expect shading=gouraud\n"
                            "set blinn_exponent=40\n"
                            "expect blinn_exponent 100..160\n"
                            "expect nothing-picked\n"
                            "expect readout.n_dot_l >= 0.5\n"
                            "capture after.png\n");
    const auto r = shadelab({"script", "s.script", "--out-dir", "out"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const auto lines = split_lines(r.err);
    ASSERT_EQ(lines.size(), 4u) << r.err;
    EXPECT_EQ(lines[0], "s.script:2: expect shading=phong: shading is gouraud, needs phong");
    EXPECT_EQ(lines[1], "s.script:5: expect blinn_exponent 100..160: blinn_exponent is 40, needs 100..160");
    EXPECT_EQ(lines[2], "s.script:7: expect readout.n_dot_l >= 0.5: readout.n_dot_l is undefined (nothing picked), "
                        "needs at least 0.5");
    EXPECT_TRUE(contains(lines[3], "3 of 5 expectations failed")) << lines[3];
    EXPECT_EQ(outputs(), (std::set<std::string>{"out", "out/after.png"}));  // the line after the failures ran
}

TEST_F(CliTest, ScriptCaptureIsAPngOfTheScriptsSize) {
    write_input("s.script", "size 160x120\nset shading=flat\ncapture shots/flat.png\nexpect shading=flat\n");
    const auto r = shadelab({"script", "s.script", "--out-dir", "out"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "s.script: 1 expectations held, 1 captures in out")) << r.out;
    const auto image = read_png(path("out/shots/flat.png"));
    ASSERT_TRUE(image);
    EXPECT_EQ(image->width, 160);
    EXPECT_EQ(image->height, 120);
}

TEST_F(CliTest, ScriptLessonsPassAndFailWithoutSavingProgress) {
    const std::filesystem::path data = make_input_folder("data");
    ASSERT_EQ(setenv("XDG_DATA_HOME", data.c_str(), 1), 0);
    write_input("s.script", "lesson " + kLessons +
                                "01-welcome.toml step 4\n"
                                "expect check failing\n"
                                "set material.ks=0\n"
                                "expect check passed\n"
                                "key right\n"
                                "expect step 5\n"
                                "answer 2\n"
                                "expect answer right\n"
                                "expect check passed\n");
    const auto r = shadelab({"script", "s.script"});
    unsetenv("XDG_DATA_HOME");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const auto lines = split_lines(r.err);
    ASSERT_EQ(lines.size(), 2u) << r.err;
    EXPECT_EQ(lines[0], "s.script:8: expect answer right: answer 2 is wrong");
    EXPECT_EQ(lines[1], "s.script:9: expect check: step 5 has no task");  // a script that cannot go on
    EXPECT_EQ(outputs(), std::set<std::string>{});                        // no progress in data/
}

TEST_F(CliTest, ScriptLessonActionsNeedALessonAndTheRightKindOfStep) {
    write_input("no-lesson.script", "frame 2\nstep next\nexpect step 1\n");
    auto r = shadelab({"script", "no-lesson.script"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "no-lesson.script:2: step needs a lesson open first (lesson FILE)\n");

    write_input("task.script", "lesson " + kLessons + "01-welcome.toml step 2\nanswer 1\n");
    r = shadelab({"script", "task.script"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "task.script:2: answer: step 2 has no question\n");

    write_input("past.script", "lesson " + kLessons + "01-welcome.toml\nanswer 4\n");
    r = shadelab({"script", "past.script"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "past.script:2: answer 4 is not accepted: the question of step 1 has answers 1 to 3\n");
}

TEST_F(CliTest, ScriptLinesThatWouldRunLongAreRefused) {
    // `frame 1000` or `drag ... steps 1000` alone took about 16 s.
    std::string keys = "key";
    for (int i = 0; i < 101; ++i) keys += " a";
    write_input("long.script",
                "frame 1000\ndrag 1 1 9 9 steps 1000\n" + keys + "\nframe 100\ndrag 1 1 9 9 steps 100\n");
    EXPECT_BAD_INPUT(shadelab({"script", "long.script"}),
                     "long.script:1: frame '1000' is not accepted: expected a number of frames from 1 to 100",
                     "long.script:2: drag steps '1000' is not accepted: expected 1 to 100",
                     "long.script:3: key: 101 keys on one line; at most 100 are accepted (each runs a frame)");
}

TEST_F(CliTest, ScriptCaptureNamesThatCannotBeWrittenAreFoundBeforeRunning) {
    write_input("names.script", "capture " + std::string(300, 'c') + ".png\ncapture a.png\ncapture ./a.png\n");
    EXPECT_BAD_INPUT(
        shadelab({"script", "names.script", "--out-dir", "out"}),
        "names.script:1: capture: the name '" + std::string(80, 'c') + "…' has 304 bytes, more than the 255",
        "names.script:3: capture './a.png' is already written on line 2 (each capture needs a name of its own)");
}

TEST_F(CliTest, ScriptCapturesMayNotReplaceWhatTheScriptReads) {
    write_input("in.png", "shading=flat\n");
    write_input("reads.script", "state in.png\ncapture in.png\n");
    EXPECT_BAD_INPUT(shadelab({"script", "reads.script"}),
                     "shadelab script: the capture on line 2 './in.png' is the same file as the input state on line 1");
}

// A script that stops at a line only the run finds wrong (status 2) leaves none of its captures.
TEST_F(CliTest, ScriptThatStopsTakesBackItsCaptures) {
    const std::string start = "size 64x48\ncapture first.png\ncapture sub/second.png\n";
    const std::vector<std::string> stops{
        "set camera.eye=0,0,0 camera.target=0,0,0\n",
        "set camera.near=50 camera.far=10\n",
        "lesson " + kLessons + "01-welcome.toml step 5\nanswer 9\n",
        "lesson " + kLessons + "01-welcome.toml step 5\nexpect check passed\n",
    };
    make_input_folder("kept");
    for (const std::string& stop : stops) {
        write_input("stop.script", start + stop + "capture never.png\n");
        const auto r = shadelab({"script", "stop.script", "--out-dir", "out"});
        EXPECT_EQ(r.exit_code, 2) << stop << r.err;
        EXPECT_EQ(outputs(), std::set<std::string>{}) << stop;
        EXPECT_EQ(shadelab({"script", "stop.script", "--out-dir", "kept"}).exit_code, 2);
        EXPECT_EQ(outputs(), std::set<std::string>{}) << "a folder that was there stays, empty: " << stop;
    }
}

TEST_F(CliTest, ScriptNeedsOneScriptFile) {
    EXPECT_BAD_INPUT(shadelab({"script"}), "shadelab script: script needs a script file");
    EXPECT_BAD_INPUT(shadelab({"script", "missing.script"}), "missing.script: cannot open");
}

}  // namespace shadelab::test
