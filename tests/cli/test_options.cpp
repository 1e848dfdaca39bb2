// `shadelab render` options: --size, --out, --pick and --report, and unknown options and commands.
#include "cli/cli_fixture.h"

namespace shadelab::test {
namespace {

using Options = CliTest;

TEST_F(Options, SizeWithZeroSideIsRefused) {
    EXPECT_BAD_INPUT(
        shadelab({"render", "--size", "0x10", "--out", "a.png"}),
        "shadelab render: --size '0x10' is not accepted: expected WxH, each side from 1 to 8192 (for example 800x600)");
}

TEST_F(Options, SizeAboveTheMaximumIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "9000x100", "--out", "a.png"}), "--size '9000x100' is not accepted");
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "8193x1", "--out", "a.png"}), "--size '8193x1' is not accepted");
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "1x8193", "--out", "a.png"}), "--size '1x8193' is not accepted");
}

TEST_F(Options, SizeAtTheMaximumIsAccepted) {
    // Without --out nothing is rendered: the only complaint must be the missing --out.
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "8192x1"}), "shadelab render: render needs --out FILE.png");
}

TEST_F(Options, SizeThatIsNotWxHIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "abc", "--out", "a.png"}), "--size 'abc' is not accepted");
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "-5x10", "--out", "a.png"}), "--size '-5x10' is not accepted");
}

TEST_F(Options, MissingOutIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "32x32"}), "shadelab render: render needs --out FILE.png");
}

TEST_F(Options, OutNotEndingInPngIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"render", "--out", "picture.jpg"}),
                     "shadelab render: --out 'picture.jpg' must end in .png");
}

TEST_F(Options, OutIntoMissingFolderNamesThePath) {
    const std::string out = path("no_such_folder/a.png").string();
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "16x16", "--out", out}), "shadelab: " + out + ": cannot write");
}

TEST_F(Options, OutThatIsAFolderIsRefused) {
    make_input_folder("sub.png");
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "16x16", "--out", "sub.png"}), "shadelab: sub.png: cannot write");
}

TEST_F(Options, ReportIntoMissingFolderWritesNothing) {
    EXPECT_BAD_INPUT(
        shadelab({"render", "--size", "16x16", "--pick", "8,8", "--report", "no_such_folder/r.json", "--out", "a.png"}),
        "shadelab: no_such_folder/r.json: cannot write");
}

TEST_F(Options, FailedOutLeavesNoReportBehind) {
    // The report is part of the result: when the PNG cannot be written, no half of the result may stay.
    const std::string out = path("no_such_folder/a.png").string();
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "16x16", "--pick", "8,8", "--report", "r.json", "--out", out}),
                     out + ": cannot write");
}

TEST_F(Options, PickOutsideTheImageIsRefused) {
    const std::string expected =
        "shadelab render: --pick '64,10' is not accepted: expected X,Y with 0 <= X < 64 and 0 <= Y < 48 (column, row "
        "from the top-left)";
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "64x48", "--pick", "64,10", "--out", "a.png"}), expected);
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "64x48", "--pick", "10,48", "--out", "a.png"}), "--pick '10,48'");
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "64x48", "--pick", "-1,0", "--out", "a.png"}), "--pick '-1,0'");
}

TEST_F(Options, PickIsCheckedAgainstSizeGivenAfterIt) {
    EXPECT_BAD_INPUT(shadelab({"render", "--pick", "100,10", "--size", "64x48", "--out", "a.png"}), "--pick '100,10'");
}

TEST_F(Options, PickWithThreeNumbersIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"render", "--pick", "1,2,3", "--out", "a.png"}),
                     "shadelab render: --pick '1,2,3' is not accepted");
}

TEST_F(Options, ReportWithoutPickIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"render", "--report", "r.json", "--out", "a.png"}),
                     "shadelab render: --report needs --pick X,Y (the pixel to report on)");
}

TEST_F(Options, UnknownOptionIsNamedWithTheAcceptedOnes) {
    // 'red' is taken as the value of --colour, not reported as a second problem.
    EXPECT_BAD_INPUT(shadelab({"render", "--colour", "red", "--out", "a.png"}),
                     "shadelab render: unknown option '--colour' for render (accepted: --lesson FILE, --step N, "
                     "--state FILE, --set KEY=VALUE, --present, --theme NAME, --ui-scale F, --high-contrast, "
                     "--no-antialiasing, --teacher-notes, "
                     "--shaders DIR, --size WxH, --plain, --ui, --pick X,Y, --report FILE.json, --out FILE.png)");
}

TEST_F(Options, UnknownCommandListsTheCommands) {
    EXPECT_BAD_INPUT(shadelab({"draw", "--out", "a.png"}),
                     "shadelab: unknown command 'draw' (accepted: render, params, check-lesson, shots, script, "
                     "handout, record, new-lesson, --help, --version)");
}

}  // namespace
}  // namespace shadelab::test
