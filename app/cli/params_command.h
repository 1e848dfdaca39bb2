#pragma once
#include "cli/command_line.h"

namespace shadelab {

// `shadelab params`: the parameter table, one parameter a line.
Subcommand add_params_command(CLI::App& shadelab);

}  // namespace shadelab
