// `--set mesh=...`: a missing, malformed or wrongly named OBJ is refused naming the file (and line).
#include "cli/cli_fixture.h"

namespace shadelab::test {
namespace {

using ObjErrors = CliTest;

TEST_F(ObjErrors, MissingFileIsNamed) {
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "mesh=/no/such.obj", "--size", "16x16", "--out", "a.png"}),
                     "shadelab: /no/such.obj: cannot open: No such file or directory");
}

TEST_F(ObjErrors, BadNumberNamesFileAndLine) {
    write_input("bad.obj", "v 0 0 0\nv 1 0 0\nv a b\nv 0 1 0\nf 1 2 4\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "mesh=bad.obj", "--size", "16x16", "--out", "a.png"}),
                     "shadelab: bad.obj:3: 'v' needs 3 numbers, got 'a b'");
}

TEST_F(ObjErrors, IndexOutOfRangeNamesFileAndLine) {
    const std::string file = SHADELAB_TEST_DATA "/cli/index_out_of_range.obj";
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "mesh=" + file, "--size", "16x16", "--out", "a.png"}),
                     "shadelab: " + file + ":5: 'v' index 7 is out of range: 3 'v' lines come before it");
}

TEST_F(ObjErrors, EveryBadLineIsReported) {
    write_input("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\ncstype bezier\nf 1 2\nf 1 2 3\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "mesh=two.obj", "--size", "16x16", "--out", "a.png"}),
                     "shadelab: two.obj:4: unknown keyword 'cstype'",
                     "shadelab: two.obj:5: 'f' needs at least 3 corners");
}

TEST_F(ObjErrors, FileWithoutFacesIsRefused) {
    write_input("empty.obj", "# nothing\nv 0 0 0\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "mesh=empty.obj", "--size", "16x16", "--out", "a.png"}),
                     "shadelab: empty.obj: no faces");
}

TEST_F(ObjErrors, PathWithoutObjExtensionIsRefused) {
    write_input("model.txt", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "mesh=model.txt", "--size", "16x16", "--out", "a.png"}),
                     "shadelab: mesh: 'model.txt' is not accepted: expected sphere, torus, cube, plane, teapot or a "
                     "path to an .obj file");
}

TEST_F(ObjErrors, GoodObjRenders) {
    write_input("tri.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
    const auto r = shadelab({"render", "--set", "mesh=tri.obj", "--size", "16x16", "--out", "a.png"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(outputs(), std::set<std::string>{"a.png"});
}

}  // namespace
}  // namespace shadelab::test
