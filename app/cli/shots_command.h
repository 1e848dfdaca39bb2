// `shadelab shots LESSON... --out-dir DIR [--size WxH] [--ui]`: every step of each lesson to a
// PNG named LESSON-stepNN.png, all in one process with one GL context. --ui adds both panels: the
// lesson pane at that step, and the controls.
#pragma once
#include "cli/command_line.h"

namespace shadelab {

Subcommand add_shots_command(CLI::App& shadelab);

}  // namespace shadelab
