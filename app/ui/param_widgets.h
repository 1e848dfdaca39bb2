// One ImGui widget per parameter of the table (core/params.h): a choice becomes radio buttons,
// a flag a checkbox, a number a slider with the table's range, a vector three sliders, a colour a
// colour editor. The panel only says which parameters go where.
#pragma once
#include "core/params.h"

namespace shadelab {

// Draws the widget of the parameter called name; returns true when the user changed it.
// label replaces the parameter's name on screen; the table's meaning is the tooltip.
bool param_widget(LabState& state, const char* name, const char* label = nullptr);

}  // namespace shadelab
