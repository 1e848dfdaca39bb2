#pragma once
#include <string>
#include <vector>

namespace shadelab {

// `shadelab shots LESSON... --out-dir DIR [--size WxH] [--ui]`: every step of each lesson to a
// PNG named LESSON-stepNN.png, all in one process with one GL context. --ui adds both panels: the
// lesson pane at that step, and the controls.
int run_shots_command(const std::vector<std::string>& args);

}  // namespace shadelab
