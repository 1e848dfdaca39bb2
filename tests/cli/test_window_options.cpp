// The window's command line, `shadelab [options]`: its bad input is refused before any window
// opens, with the same messages as the subcommands'.
#include "cli/cli_fixture.h"

namespace shadelab::test {
namespace {

using WindowOptions = CliTest;

TEST_F(WindowOptions, ALessonWithoutAFileNeedsAValue) {
    EXPECT_BAD_INPUT(shadelab({"--lesson"}), "shadelab: --lesson needs a value: a lesson file (.toml)");
    EXPECT_BAD_INPUT(shadelab({"--lesson", "--present"}), "shadelab: --lesson needs a value: a lesson file (.toml)");
}

TEST_F(WindowOptions, AMissingLessonIsNamed) {
    EXPECT_BAD_INPUT(shadelab({"--lesson", "no-such.toml"}), "shadelab: --lesson no-such.toml: cannot open");
}

TEST_F(WindowOptions, EveryBadValueIsALine) {
    EXPECT_BAD_INPUT(
        shadelab({"--size", "abc", "--benchmark-frames", "0", "--screenshot", "shot.jpg", "--set", "colour=1"}),
        "shadelab: --size 'abc' is not accepted: expected WxH, each side from 1 to 8192 (for example 1440x900)",
        "shadelab: --benchmark-frames '0' is not accepted: expected a positive integer",
        "shadelab: --screenshot 'shot.jpg' must end in .png", "shadelab: --set unknown key 'colour'");
}

TEST_F(WindowOptions, TheExportFolderAndTheScreenshotsFrameAreChecked) {
    write_input("a-file", "");
    EXPECT_BAD_INPUT(shadelab({"--export-dir", "no-such-folder"}),
                     "shadelab: --export-dir 'no-such-folder' is not accepted: it is not an existing folder");
    EXPECT_BAD_INPUT(shadelab({"--export-dir", "a-file"}),
                     "shadelab: --export-dir 'a-file' is not accepted: it is not an existing folder");
    EXPECT_BAD_INPUT(shadelab({"--screenshot", "a.png", "--screenshot-after", "0"}),
                     "shadelab: --screenshot-after '0' is not accepted: expected a whole number of frames from 1 to "
                     "100000");
    EXPECT_BAD_INPUT(shadelab({"--screenshot-after", "5"}), "shadelab: --screenshot-after needs --screenshot FILE.png");
}

TEST_F(WindowOptions, AnUnknownOptionGetsTheLikelySpelling) {
    EXPECT_BAD_INPUT(shadelab({"--save-sate", "after.state"}),
                     "shadelab: unknown option '--save-sate' (did you mean '--save-state'? accepted: --lesson FILE, ");
}

// The monitor GLFW does not report is refused once the window starts (tests/window/presenter_test.sh).
TEST_F(WindowOptions, AMonitorIsNamedOnlyForFullscreen) {
    EXPECT_BAD_INPUT(shadelab({"--monitor", "2"}),
                     "shadelab: --monitor needs --present or --fullscreen (it names the monitor the view fills)");
    EXPECT_BAD_INPUT(shadelab({"--present", "--monitor"}),
                     "shadelab: --monitor needs a value: a monitor's number (from 1) or name");
}

TEST_F(WindowOptions, ALessonFileWithoutTheOptionSaysHowToOpenIt) {
    EXPECT_BAD_INPUT(shadelab({"welcome.toml"}),
                     "shadelab: unknown command 'welcome.toml' (a lesson opens with --lesson welcome.toml; accepted: "
                     "render, params, check-lesson, shots, script, handout, record, new-lesson, --help, --version)");
}

}  // namespace
}  // namespace shadelab::test
