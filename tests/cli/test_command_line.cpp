// The one command-line parser: every subcommand has a generated --help, a missing value and an
// unknown option read the same in every command, and each problem is one line.
#include "cli/cli_fixture.h"

namespace shadelab::test {
namespace {

using CommandLine = CliTest;

const std::vector<std::string> kSubcommands{"render", "params", "check-lesson", "shots", "script", "handout", "record"};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST_F(CommandLine, EverySubcommandHasItsHelp) {
    for (const std::string& subcommand : kSubcommands) {
        const auto r = shadelab({subcommand, "--help"});
        EXPECT_EQ(r.exit_code, 0) << subcommand << ": " << r.err;
        EXPECT_TRUE(contains(r.out, "Usage: shadelab " + subcommand + " [OPTIONS]")) << r.out;
        EXPECT_EQ(r.err, "") << subcommand;
    }
    EXPECT_EQ(outputs(), std::set<std::string>{});
}

TEST_F(CommandLine, RenderHelpShowsItsOptions) {
    const auto r = shadelab({"render", "--help"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* option :
         {"--out FILE.png", "--size WxH", "--pick X,Y", "--lesson FILE", "--set KEY=VALUE", "--present"})
        EXPECT_TRUE(contains(r.out, option)) << option << " in\n" << r.out;
    EXPECT_FALSE(contains(r.out, "--save-state")) << "a window option";
}

TEST_F(CommandLine, TheMainHelpListsEverySubcommand) {
    const auto r = shadelab({"--help"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const std::string& subcommand : kSubcommands)
        EXPECT_TRUE(contains(r.out, "\n  " + subcommand + " ")) << subcommand;
    const auto all = shadelab({"--help-all"});
    ASSERT_EQ(all.exit_code, 0) << all.err;
    EXPECT_TRUE(contains(all.out, "--out-dir DIR")) << "shots' options too";
}

TEST_F(CommandLine, ASizeWithoutAValueReadsTheSameInEveryCommand) {
    const std::string needs = "--size needs a value: WxH, each side from 1 to 8192";
    EXPECT_BAD_INPUT(shadelab({"render", "--out", "a.png", "--size"}), "shadelab render: " + needs);
    EXPECT_BAD_INPUT(shadelab({"shots", "a.toml", "--out-dir", "out", "--size"}), "shadelab shots: " + needs);
    EXPECT_BAD_INPUT(shadelab({"handout", "a.toml", "--out", "out", "--size"}), "shadelab handout: " + needs);
    EXPECT_BAD_INPUT(shadelab({"--size"}), "shadelab: " + needs);
}

TEST_F(CommandLine, AValueMissingBeforeTheNextOptionIsNamedAndTheRestIsRead) {
    // --out still gets its value: the only problem is the --size without one.
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "--out", "a.png"}), "shadelab render: --size needs a value: WxH");
}

TEST_F(CommandLine, AValueMayFollowAnEqualsSign) {
    EXPECT_BAD_INPUT(shadelab({"render", "--size=abc", "--out=a.png"}),
                     "shadelab render: --size 'abc' is not accepted");
}

TEST_F(CommandLine, AnUnknownOptionIsReportedWithoutItsValue) {
    const auto r = shadelab({"render", "--save-state", "X", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: unknown option '--save-state' for render (accepted: --lesson FILE");
    EXPECT_FALSE(contains(r.err, "'X'")) << r.err;
}

TEST_F(CommandLine, AnUnknownOptionGetsTheLikelySpelling) {
    EXPECT_BAD_INPUT(shadelab({"render", "--sise", "10x10", "--out", "a.png"}),
                     "unknown option '--sise' for render (did you mean '--size'? accepted: ");
    EXPECT_BAD_INPUT(shadelab({"shots", "a.toml", "--out-dri", "out"}),
                     "shadelab shots: unknown option '--out-dri' for shots (did you mean '--out-dir'? accepted: "
                     "--out-dir DIR, --size WxH, --ui, --theme NAME, --ui-scale F, --high-contrast, --no-antialiasing)",
                     "shots needs --out-dir DIR");
}

TEST_F(CommandLine, AWordWhereNoneIsTakenIsNamed) {
    EXPECT_BAD_INPUT(shadelab({"render", "picture.png", "--out", "a.png"}),
                     "shadelab render: 'picture.png' is not accepted: render takes options only");
    EXPECT_BAD_INPUT(shadelab({"params", "shading"}),
                     "shadelab params: 'shading' is not accepted: params takes no arguments");
    EXPECT_BAD_INPUT(shadelab({"script", "a.script", "b.script"}),
                     "shadelab script: 'b.script' is not accepted: script takes one script file");
}

TEST_F(CommandLine, EveryProblemOfEveryOptionIsALine) {
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "0x0", "--ui-scale", "9", "--step", "two", "--pick", "--out"}),
                     "--size '0x0' is not accepted", "--step 'two' is not accepted", "--ui-scale '9' is not accepted",
                     "--step needs a lesson", "--pick needs a value", "--out needs a value");
}

TEST_F(CommandLine, AnOptionBeforeTheSubcommandIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"--present", "render", "--out", "a.png"}),
                     "shadelab: '--present' comes before 'render': the options of render come after its name");
}

TEST_F(CommandLine, AFlagWithAValueItCannotTakeIsRefused) {
    const auto r = shadelab({"render", "--ui=maybe", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "shadelab render: ");
    EXPECT_TRUE(contains(r.err, "--ui") && contains(r.err, "maybe")) << r.err;
}

}  // namespace
}  // namespace shadelab::test
