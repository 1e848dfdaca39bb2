// `shadelab script FILE [--out-dir DIR]`: runs a test script (the format: tests/scripts/README.md)
// headless, in one process with one GL context. Exit 0 when every expectation holds, 1 when one
// fails (each failure is reported, the script goes on), 2 for a bad script (nothing is run or
// written) or one that cannot go on.
#pragma once
#include "cli/command_line.h"

namespace shadelab {

Subcommand add_script_command(CLI::App& shadelab);

}  // namespace shadelab
