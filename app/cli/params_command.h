#pragma once

namespace shadelab {

// `shadelab params`: the parameter table, one parameter a line.
int run_params_command();

}  // namespace shadelab
