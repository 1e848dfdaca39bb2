// One ImGui widget per parameter of the table (core/params.h): a choice becomes radio buttons,
// a flag a checkbox, a number a slider with the table's range, a vector three sliders, a colour a
// colour editor. The panel only says which parameters go where.
#pragma once
#include "core/params.h"
#include "ui/ui_state.h"

#include <string>
#include <string_view>

namespace shadelab {

// Draws the widget of the parameter called name; returns true when the user changed it.
// label replaces the parameter's name on screen; the table's meaning is the tooltip.
// A highlighted parameter (one of panel.highlight, a lesson step's) is drawn inside a bright frame.
bool param_widget(LabState& state, PanelState& panel, const char* name, const char* label = nullptr);

bool is_highlighted(const PanelState& panel, std::string_view name);
// Frames the last item (or group) when name is highlighted, for widgets drawn without param_widget;
// the first one of panel.scroll_to met after a change of highlight is scrolled into view.
void frame_if_highlighted(PanelState& panel, std::string_view name);

}  // namespace shadelab
