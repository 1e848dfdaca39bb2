// `shadelab record [LAB OPTIONS] [--size WxH] [--ui] (--orbit SECONDS | --sweep KEY=FROM..TO [--log]
// | --toggle KEY=A,B) [--frames N] [--fps F] --out FILE.gif`: an animation of the lab, headless,
// each frame the lab's own frame (as `render` draws it) of the state core/animation.h gives it,
// encoded as an animated GIF with giflib. A progress bar goes to stderr when it is a terminal.
#pragma once
#include "cli/command_line.h"

namespace shadelab {

Subcommand add_record_command(CLI::App& shadelab);

}  // namespace shadelab
