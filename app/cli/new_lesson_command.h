#pragma once
#include "cli/command_line.h"

namespace shadelab {

// `shadelab new-lesson FILE [--title TEXT]`: starts a lesson file (never over an existing file)
// with one step of the lab's defaults, which check-lesson accepts.
Subcommand add_new_lesson_command(CLI::App& shadelab);

}  // namespace shadelab
