// Widgets whose text fits the width they have: in a narrow panel (a small window, a large UI
// scale) a label goes on its own line and a row of choices wraps, instead of being cut.
#pragma once
#include <string>

namespace shadelab {

// Puts the next item on this line when width more fits in it, else on the next.
void same_line_if_fits(float width);
float radio_button_width(const char* label);
float button_width(const char* label);

// A checkbox whose label wraps beside it when it is longer than the line.
bool fitted_checkbox(const char* label, bool* value);

// The label to give a widget that prints its label at its right (a slider, a colour editor):
// label itself when it fits in the room the item width leaves; otherwise label is printed on its
// own line above, the widget spans the line, and the label to give it is "##" + label.
std::string fitted_label(const char* label);

}  // namespace shadelab
