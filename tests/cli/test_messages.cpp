// What a message echoes: control bytes escaped (ESC, BEL and NUL reached the terminal), values
// cut at 80 characters with "…" (one line of 1 MiB was echoed whole), and what it says is true
// (a file in place of a folder is not "a folder that does not exist"; '' and options are not files).
#include "cli/cli_fixture.h"

#include <unistd.h>

namespace shadelab::test {
namespace {

using Messages = CliTest;

bool has_control_bytes(const std::string& text) {
    for (const char c : text)
        if (c != '\n' && (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)) return true;
    return false;
}

TEST_F(Messages, ControlBytesAreShownEscaped) {
    const auto r = shadelab({"render", "--set", "shading=\x1b[31mred\a", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "--set shading: '\\x1b[31mred\\x07' is not accepted: expected one of flat, gouraud, phong");
    EXPECT_FALSE(has_control_bytes(r.err)) << r.err;
    write_input("esc.state", std::string("shading=a\0b\x1b", 12) + "\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "esc.state", "--out", "a.png"}),
                     "esc.state:1: shading: 'a\\x00b\\x1b' is not accepted");
    write_input("esc.toml", "title = \"t\\u001b[2J\"\n[[step]]\ntitle = \"s\"\ntext = \"x\"\n");
    const auto ok = shadelab({"check-lesson", "esc.toml"});
    EXPECT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_EQ(ok.out, "esc.toml: ok, 1 steps, 0 claims (t\\x1b[2J)\n");
}

TEST_F(Messages, LongValuesAreCut) {
    const std::string cut = std::string(80, '9') + "…'";
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "exponent=" + std::string(100000, '9'), "--out", "a.png"}),
                     "--set exponent: '" + cut + " is not accepted: expected a number in [1, 2048]");
    write_input("long.state", "exponent=" + std::string(1000000, '9') + "\n");
    const auto r = shadelab({"render", "--state", "long.state", "--out", "a.png"});
    EXPECT_BAD_INPUT(r, "long.state:1: exponent: '" + cut);
    EXPECT_LT(r.err.size(), 300u);
    std::string list = "1";
    for (int i = 0; i < 50000; ++i) list += ",1";
    const auto l = shadelab({"render", "--set", "scale=" + list, "--out", "a.png"});
    EXPECT_BAD_INPUT(l, "--set scale: '1,1,1,");
    EXPECT_LT(l.err.size(), 300u);
}

TEST_F(Messages, AFileWhereAFolderShouldBeIsNamedSo) {
    write_input("file", "not a folder");
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "16x12", "--out", "file/a.png"}),
                     "shadelab: file/a.png: cannot write: file is not a folder");
    EXPECT_BAD_INPUT(shadelab({"handout", std::string(SHADELAB_SOURCE_DIR) + "/lessons/08-clip-space.toml", "--out",
                               "file/sub", "--size", "16x12"}),
                     "shadelab handout: cannot create the folder file/sub: file is not a folder");
}

TEST_F(Messages, AReadOnlyFolderIsNamedSo) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
    const auto folder = make_input_folder("ro");
    ASSERT_EQ(::chmod(folder.c_str(), 0555), 0);
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "16x12", "--out", "ro/a.png"}),
                     "ro/a.png: cannot write (create a temporary file): Permission denied");
}

TEST_F(Messages, CheckLessonNamesWhatIsNotAFile) {
    // `check-lesson ''` printed ": cannot open", naming nothing.
    EXPECT_BAD_INPUT(shadelab({"check-lesson", ""}),
                     "'': cannot open: the file name is empty (expected a lesson file)");
    EXPECT_BAD_INPUT(shadelab({"check-lesson", "--size", "a.toml"}),
                     "shadelab check-lesson: unknown option '--size' for check-lesson (check-lesson takes no options)");
}

}  // namespace
}  // namespace shadelab::test
