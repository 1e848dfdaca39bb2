// `--state FILE`: errors name FILE:LINE; the file is applied first and --set has the last word.
#include "cli/cli_fixture.h"

#include "core/png_io.h"

#include <nlohmann/json.hpp>

namespace shadelab::test {
namespace {

using StateFiles = CliTest;

const std::string kData = SHADELAB_TEST_DATA "/cli/";

TEST_F(StateFiles, BadLineNamesFileAndLine) {
    const std::string file = kData + "bad_line.state";
    EXPECT_BAD_INPUT(shadelab({"render", "--state", file, "--out", "a.png"}),
                     "shadelab render: " + file + ":4: exponent: '0' is not accepted: expected a number in [1, 2048]");
}

TEST_F(StateFiles, EveryBadLineIsReported) {
    write_input("two.state", "exponent=0\n# fine\nshading=gourad\nlighting=blinn-phong\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "two.state", "--out", "a.png"}), "two.state:1: exponent",
                     "two.state:3: shading: 'gourad'");
}

TEST_F(StateFiles, MissingFileIsNamed) {
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "/no/such.state", "--out", "a.png"}),
                     "shadelab render: --state /no/such.state: cannot open: No such file or directory");
}

// The colour of the top-left pixel (background in a --plain render of the default sphere).
glm::vec3 corner_color(const std::filesystem::path& png) {
    const auto image = read_png(png);
    return image ? image->color(0, 0) : glm::vec3(-1.0f);
}

TEST_F(StateFiles, StateFileIsApplied) {
    const auto r = shadelab(
        {"render", "--plain", "--size", "32x24", "--state", kData + "green_background.state", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(corner_color(path("a.png")), glm::vec3(0, 1, 0));
}

TEST_F(StateFiles, SetOverridesStateWhereverItComes) {
    // --set before --state on the command line still wins: state files are applied first.
    const auto r = shadelab({"render", "--plain", "--size", "32x24", "--set", "background=1,0,0", "--state",
                             kData + "green_background.state", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(corner_color(path("a.png")), glm::vec3(1, 0, 0));
}

TEST_F(StateFiles, ReportShowsStateAndOverride) {
    write_input("s.state", "shading=flat\nlighting=blinn-phong\nviewer=infinite\n");
    const auto r = shadelab({"render", "--size", "32x24", "--state", "s.state", "--set", "shading=gouraud", "--pick",
                             "16,12", "--report", "r.json", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(read_file(path("r.json")));
    EXPECT_EQ(j.at("shading"), "gouraud");       // from --set
    EXPECT_EQ(j.at("lighting"), "blinn-phong");  // from the file
    EXPECT_EQ(j.at("viewer"), "infinite");       // from the file
    EXPECT_EQ(outputs(), (std::set<std::string>{"a.png", "r.json"}));
}

}  // namespace
}  // namespace shadelab::test
