// `--set normal_map=...`: a PNG that is missing or is no normal map is refused naming the file and
// what is accepted; an OBJ without texture coordinates is refused when a normal map or tangent
// space asks for them, and renders for everything else.
#include "cli/cli_fixture.h"

namespace shadelab::test {
namespace {

using NormalMapFiles = CliTest;

const std::string kTriangle = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";

TEST_F(NormalMapFiles, MissingFileIsNamedWithWhatIsAccepted) {
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "normal_map=no-such.png", "--size", "16x16", "--out", "a.png"}),
                     "shadelab: normal_map: 'no-such.png': no such file (expected none, bumps, bricks, waves or a "
                     "PNG file");
}

TEST_F(NormalMapFiles, AFileThatIsNoPngIsRefused) {
    write_input("map.png", "GIF89a, not a PNG");
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "normal_map=map.png", "--size", "16x16", "--out", "a.png"}),
                     "shadelab: normal_map: 'map.png': cannot be read as a PNG image");
}

TEST_F(NormalMapFiles, AnObjWithoutTextureCoordinatesIsRefusedOnlyWhenAsked) {
    write_input("tri.obj", kTriangle);
    EXPECT_BAD_INPUT(
        shadelab({"render", "--set", "mesh=tri.obj", "--set", "normal_map=bumps", "--size", "16x16", "--out", "a.png"}),
        "shadelab: 'tri.obj': has no texture coordinates (not every face corner names a vt), and "
        "normal_map=bumps needs them");
    EXPECT_BAD_INPUT(
        shadelab({"render", "--set", "mesh=tri.obj", "--set", "space=tangent", "--size", "16x16", "--out", "a.png"}),
        "space=tangent needs them");
    const auto r = shadelab({"render", "--set", "mesh=tri.obj", "--size", "16x16", "--out", "a.png"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(NormalMapFiles, AnObjWithTextureCoordinatesTakesAMap) {
    write_input("tri.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0.5 1\nf 1/1 2/2 3/3\n");
    const auto r = shadelab({"render", "--set", "mesh=tri.obj", "--set", "normal_map=waves", "--set", "space=tangent",
                             "--size", "16x16", "--out", "a.png"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(outputs(), std::set<std::string>{"a.png"});
}

}  // namespace
}  // namespace shadelab::test
