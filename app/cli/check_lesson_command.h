#pragma once
#include <string>
#include <vector>

namespace shadelab {

// `shadelab check-lesson FILE...`: validates lessons; every problem is one "FILE:LINE:COLUMN:" line.
int run_check_lesson_command(const std::vector<std::string>& files);

}  // namespace shadelab
