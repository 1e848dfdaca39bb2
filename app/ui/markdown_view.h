// Lesson text in the panel: Markdown (markdown_blocks.h) drawn with ImGui at the cursor, wrapped
// to the width of the content region, in the session's fonts: headings larger and bold, strong
// bold, emphasis oblique, code in the mono font on a rounded background, lists indented with a
// hanging wrap, code blocks and block quotes set off, links coloured (their address in a tooltip).
#pragma once
#include "ui/imgui_session.h"

#include <string_view>

namespace shadelab {

// Draws inside the current window and moves the cursor below the text, like ImGui::TextWrapped.
void draw_markdown(std::string_view markdown, const UiFonts& fonts);

}  // namespace shadelab
