// `shadelab handout LESSON --out DIR [--size WxH] [--teacher-notes]`: the lesson as one
// self-contained, printable HTML page, DIR/<lesson file stem>.html (cli/handout_html.h), with each
// step's 3D view rendered headless, as `shadelab shots` renders it. Bad input writes nothing.
#pragma once
#include "cli/command_line.h"

namespace shadelab {

Subcommand add_handout_command(CLI::App& shadelab);

}  // namespace shadelab
