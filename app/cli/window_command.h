// `shadelab [options]`: the lab in a window (platform/window.h), opened with the lab options
// (cli/lab_options.h) and the window's own. Without a display, what the window would show is
// rendered headless and its path printed.
#pragma once
#include "cli/command_line.h"

#include <functional>

namespace shadelab {

// Adds the window's options to the shadelab app itself; returns what opens the window once the
// command line is parsed (with no subcommand).
std::function<int()> add_window_options(CLI::App& shadelab);

}  // namespace shadelab
