#pragma once
#include "cli/command_line.h"

namespace shadelab {

// `shadelab check-lesson FILE...`: validates lessons; every problem is one "FILE:LINE:COLUMN:" line.
Subcommand add_check_lesson_command(CLI::App& shadelab);

}  // namespace shadelab
