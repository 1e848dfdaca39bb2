// `shadelab script FILE [--out-dir DIR]`: runs a test script (script_parser.h describes the format)
// headless, in one process with one GL context. Exit 0 when every expectation holds, 1 when one
// fails (each failure is reported, the script goes on), 2 for a bad script (nothing is run or
// written) or one that cannot go on.
#pragma once
#include <string>
#include <vector>

namespace shadelab {

int run_script_command(const std::vector<std::string>& args);

}  // namespace shadelab
