// The process helper itself: it captures both streams and the exit status, and kills a hang.
#include "support/run_process.h"

#include <gtest/gtest.h>

namespace shadelab::test {
namespace {

TEST(RunProcess, CapturesStreamsAndStatus) {
    const auto r = run_process("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"});
    EXPECT_EQ(r.out, "out\n");
    EXPECT_EQ(r.err, "err\n");
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_FALSE(r.timed_out);
}

TEST(RunProcess, KillsAProgramPastItsTimeout) {
    const auto r = run_process("/bin/sleep", {"30"}, {}, std::chrono::milliseconds(200));
    EXPECT_TRUE(r.timed_out);
    EXPECT_EQ(r.signal, 9);
    EXPECT_EQ(r.exit_code, -1);
}

TEST(RunProcess, ArgumentsAreNotInterpretedByAShell) {
    const auto r = run_process("/bin/echo", {"a b", "$HOME", "*"});
    EXPECT_EQ(r.out, "a b $HOME *\n");
}

}  // namespace
}  // namespace shadelab::test
