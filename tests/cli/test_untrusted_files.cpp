// Files that are not what they seem: what is not a regular file is refused at once wherever an
// input is read (a FIFO hung every reader, /dev/zero was read without end), a read error is an
// error naming the file, every input has a size limit, and no output replaces a device, a FIFO,
// another output or an input.
#include "cli/cli_fixture.h"
#include "support/special_files.h"

#include <unistd.h>

namespace shadelab::test {
namespace {

using UntrustedFiles = CliTest;

const std::string kLesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/03-blinn-phong-halfway.toml";

TEST_F(UntrustedFiles, AFifoIsRefusedByEveryReaderWithoutWaiting) {
    for (const char* name : {"pipe.state", "pipe.obj", "pipe.toml", "pipe.script"})
        ASSERT_TRUE(make_fifo(add_input(name)));
    write_input("state.script", "state pipe.state\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "pipe.state", "--out", "a.png"}),
                     "shadelab render: --state pipe.state: cannot open: it is a FIFO (named pipe), not a state file");
    EXPECT_BAD_INPUT(shadelab({"render", "--set", "mesh=pipe.obj", "--out", "a.png"}),
                     "shadelab: pipe.obj: cannot open: it is a FIFO (named pipe), not an OBJ file");
    EXPECT_BAD_INPUT(shadelab({"render", "--lesson", "pipe.toml", "--out", "a.png"}),
                     "shadelab render: --lesson pipe.toml: cannot open: it is a FIFO (named pipe), not a lesson file");
    EXPECT_BAD_INPUT(shadelab({"check-lesson", "pipe.toml"}),
                     "pipe.toml: cannot open: it is a FIFO (named pipe), not a lesson file");
    EXPECT_BAD_INPUT(shadelab({"script", "pipe.script"}),
                     "pipe.script: cannot open: it is a FIFO (named pipe), not a script");
    EXPECT_BAD_INPUT(shadelab({"script", "state.script"}),
                     "state.script:1: ./pipe.state: cannot open: it is a FIFO (named pipe), not a state file");
}

TEST_F(UntrustedFiles, ADeviceIsNotReadWithoutEnd) {
    // --state /dev/zero took 2 GB of memory and 27 s, then wrote a PNG.
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "/dev/zero", "--out", "a.png"}),
                     "shadelab render: --state /dev/zero: cannot open: it is a character device, not a state file");
}

TEST_F(UntrustedFiles, AFailedReadIsAnErrorNamingTheFile) {
    // /proc/self/mem fails to read (EIO): it gave the default state, and "0 expectations held".
    std::filesystem::create_symlink("/proc/self/mem", add_input("mem.state"));
    write_input("mem.script", "state mem.state\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "mem.state", "--out", "a.png"}),
                     "shadelab render: --state mem.state: cannot read: Input/output error");
    EXPECT_BAD_INPUT(shadelab({"script", "mem.script"}), "mem.script:1: ./mem.state: cannot read: Input/output error");
}

TEST_F(UntrustedFiles, EveryInputHasASizeLimit) {
    ASSERT_EQ(::truncate(write_input("big.state", "").c_str(), 2 << 20), 0);  // sparse: no disk used
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "big.state", "--out", "a.png"}),
                     "--state big.state: cannot read: it has more than 1 MiB, the most a state file may have");
}

TEST_F(UntrustedFiles, ADeviceNodeGivenAsAnOutputIsRefusedAndStaysADevice) {
    // --out, --report (and the window's --save-state) replaced a copy of /dev/null with a regular
    // file, and exited 0; as root, --report /dev/null would have replaced the system's.
    SKIP_UNLESS_NULL_DEVICE(add_input("null.png"));
    ASSERT_TRUE(make_null_device(add_input("null.json")));
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "16x12", "--out", "null.png"}),
                     "shadelab: null.png: cannot write: it is a character device, not a regular file");
    EXPECT_TRUE(is_character_device(path("null.png")));
    EXPECT_BAD_INPUT(
        shadelab({"render", "--size", "16x12", "--pick", "8,6", "--report", "null.json", "--out", "a.png"}),
        "shadelab: null.json: cannot write: it is a character device, not a regular file");
    EXPECT_TRUE(is_character_device(path("null.json")));
}

TEST_F(UntrustedFiles, AFifoGivenAsAnOutputIsRefusedWithoutWaiting) {
    ASSERT_TRUE(make_fifo(add_input("pipe.png")));
    EXPECT_BAD_INPUT(shadelab({"render", "--size", "16x12", "--out", "pipe.png"}),
                     "shadelab: pipe.png: cannot write: it is a FIFO (named pipe), not a regular file");
}

TEST_F(UntrustedFiles, AnOutputOnAnotherOutputOrOnAnInputIsRefused) {
    // --report and --out on one path exited 0, and the JSON replaced the PNG.
    const std::string own = " (each output needs a file of its own, and no input may be overwritten)";
    EXPECT_BAD_INPUT(shadelab({"render", "--pick", "1,1", "--report", "./a.png", "--out", "a.png"}),
                     "shadelab render: --report './a.png' is the same file as --out" + own);
    write_input("in.png", "shading=flat\n");
    EXPECT_BAD_INPUT(shadelab({"render", "--state", "in.png", "--out", "in.png"}),
                     "shadelab render: --out 'in.png' is the same file as the input --state" + own);
    write_input("s.state", "shading=flat\n");
    ASSERT_EQ(::link(path("s.state").c_str(), add_input("hard.json").c_str()), 0);
    EXPECT_BAD_INPUT(
        shadelab({"render", "--state", "s.state", "--pick", "1,1", "--report", "hard.json", "--out", "a.png"}),
        "--report 'hard.json' is the same file as the input --state" + own);
    EXPECT_BAD_INPUT(shadelab({"--state", "s.state", "--save-state", "s.state"}),
                     "shadelab: --save-state 's.state' is the same file as the input --state" + own);
    EXPECT_BAD_INPUT(shadelab({"--screenshot", "w.png", "--save-state", "w.png"}),
                     "shadelab: --save-state 'w.png' is the same file as --screenshot" + own);
}

TEST_F(UntrustedFiles, TheLowestStepIsRefusedWithoutOverflow) {
    // --step -2147483648 overflowed a signed int (UBSan) in render_command.cpp.
    EXPECT_BAD_INPUT(shadelab({"render", "--lesson", kLesson, "--step", "-2147483648", "--out", "a.png"}),
                     "shadelab render: --step -2147483648 is not accepted: " + kLesson + " has steps 1 to 10");
    EXPECT_BAD_INPUT(shadelab({"render", "--step", "-2147483648", "--out", "a.png"}),
                     "shadelab render: --step needs a lesson");
}

}  // namespace
}  // namespace shadelab::test
