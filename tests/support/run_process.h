// Runs a program with arguments (fork/execv, no shell), capturing stdout, stderr and the exit status.
#pragma once
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::test {

struct ProcessResult {
    int exit_code = -1;      // the exit status when the program exited normally, else -1
    int signal = 0;          // the signal that ended it, else 0
    bool timed_out = false;  // it ran past the timeout and was killed
    std::string out;         // everything written to stdout
    std::string err;         // everything written to stderr
};

// Runs program with args in working_directory (empty: the current one). A program still running
// after timeout is killed with SIGKILL, so a hang fails a test instead of blocking it.
ProcessResult run_process(const std::filesystem::path& program, const std::vector<std::string>& args,
                          const std::filesystem::path& working_directory = {},
                          std::chrono::milliseconds timeout = std::chrono::seconds(60));

// The text split into lines, without their '\n' (a last line without '\n' counts too).
std::vector<std::string> split_lines(const std::string& text);

}  // namespace shadelab::test
