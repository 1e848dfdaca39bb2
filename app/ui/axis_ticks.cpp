#include "ui/axis_ticks.h"

#include <initializer_list>

namespace shadelab {

int degree_tick_step(float axis_width, float label_width, float gap) {
    for (const int step : {15, 30, 45})
        if (axis_width * float(step) / 90.0f >= label_width + gap) return step;
    return 90;
}

}  // namespace shadelab
