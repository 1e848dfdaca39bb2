// One ImGui widget per parameter of the table (core/params.h): a choice becomes radio buttons,
// a flag a checkbox, a number a slider with the table's range, a vector three sliders, a colour a
// colour editor. The panel only says which parameters go where.
#pragma once
#include "core/params.h"

#include <string>
#include <vector>

namespace shadelab {

// Draws the widget of the parameter called name; returns true when the user changed it.
// label replaces the parameter's name on screen; the table's meaning is the tooltip.
// A highlighted parameter (one a lesson step points at) is drawn inside a bright frame.
bool param_widget(LabState& state, const char* name, const char* label = nullptr);

// The parameters to highlight from now on (the panel sets them each frame from UiState::highlight).
void set_highlighted_params(const std::vector<std::string>& names);
bool is_highlighted(const std::string& name);
// Frames the last item (or group) when name is highlighted; for widgets drawn without param_widget.
void frame_if_highlighted(const std::string& name);

}  // namespace shadelab
