// The few text styles the panels share, so that every warning, note and number looks the same in
// the panel's sections (readout_view, matrix_view, lobe_plot) and in the side pane.
#pragma once
#include <string>

namespace shadelab {

void warning_box(const char* text);  // amber text in an amber frame, wrapped to the panel
void note_text(const char* text);    // a quieter wrapped line: explanations, hints
void status_text(const char* text);  // an amber wrapped line: what is happening at the pick
std::string fixed(float value, int decimals = 3, int width = 0);  // printf %*.*f, never "-0.000"

}  // namespace shadelab
