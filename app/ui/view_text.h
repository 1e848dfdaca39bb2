// Text and boxes drawn over the 3D view (ImGui's background draw list, in points): text with a
// halo in the theme's colour so it reads over the surface and the background alike, and the
// theme's box behind legends, captions and numbers.
#pragma once
#include <imgui.h>

namespace shadelab {

// text at its top-left corner, ringed by a halo halo points wide.
void draw_haloed_text(ImDrawList* list, ImFont* font, float size, ImVec2 at, ImU32 color, const char* text, float halo);
void draw_view_box(ImDrawList* list, ImVec2 min, ImVec2 max, float rounding);
ImU32 view_box_text_color();

}  // namespace shadelab
