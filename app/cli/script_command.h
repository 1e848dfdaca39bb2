// `shadelab script FILE [--out-dir DIR]`: runs a test script headless, in one process with one GL
// context. The format, its messages and exit statuses: tests/scripts/README.md.
#pragma once
#include "cli/command_line.h"

namespace shadelab {

Subcommand add_script_command(CLI::App& shadelab);

}  // namespace shadelab
