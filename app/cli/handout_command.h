// `shadelab handout LESSON --out DIR [--size WxH] [--teacher-notes]`: the lesson as one
// self-contained, printable HTML page, DIR/<lesson file stem>.html (cli/handout_html.h), with each
// step's 3D view rendered headless, as `shadelab shots` renders it. Bad input writes nothing.
#pragma once
#include <string>
#include <vector>

namespace shadelab {

int run_handout_command(const std::vector<std::string>& args);

}  // namespace shadelab
