#pragma once
#include <string>
#include <vector>

namespace shadelab {

// `shadelab shots LESSON... --out-dir DIR [--size WxH] [--ui]`: every step of each lesson to a
// PNG named LESSON-stepNN.png, all in one process with one GL context.
int run_shots_command(const std::vector<std::string>& args);

}  // namespace shadelab
