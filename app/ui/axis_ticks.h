// Tick labels along an axis of angles from 0° to 90° (the heatmap's colour bar, the lobe plot):
// as many as fit without running together.
#pragma once

namespace shadelab {

// The step in degrees (15, 30, 45 or 90) between labelled ticks on an axis axis_width long whose
// widest label is label_width wide: the smallest that leaves at least gap between neighbours.
int degree_tick_step(float axis_width, float label_width, float gap);

}  // namespace shadelab
