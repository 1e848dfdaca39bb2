// The heatmap's tick labels never run together: the step between labelled ticks leaves at least
// the gap between neighbouring labels, and is the smallest of 15°, 30°, 45° that does (else 90°).
#include "ui/axis_ticks.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(AxisTicks, TheSmallestStepWhoseLabelsKeepTheirGap) {
    // Labels 30 wide with a gap of 6 need 36 between ticks: 90° over 216 gives 36 at 15°.
    EXPECT_EQ(degree_tick_step(216.0f, 30.0f, 6.0f), 15);
    EXPECT_EQ(degree_tick_step(215.0f, 30.0f, 6.0f), 30);
    EXPECT_EQ(degree_tick_step(108.0f, 30.0f, 6.0f), 30);
    EXPECT_EQ(degree_tick_step(107.0f, 30.0f, 6.0f), 45);
    EXPECT_EQ(degree_tick_step(71.0f, 30.0f, 6.0f), 90);  // only 0° and 90°
}

TEST(AxisTicks, NeighboursNeverOverlapAtAnyWidth) {
    for (float width = 40.0f; width < 2000.0f; width += 7.0f) {
        const int step = degree_tick_step(width, 40.0f, 8.0f);
        if (step == 90) continue;  // the two ends, as far apart as the axis allows
        EXPECT_GE(width * float(step) / 90.0f, 48.0f) << "axis " << width << ", step " << step;
    }
}
