#pragma once
#include "ui/imgui_session.h"

namespace shadelab {

// The keyboard and mouse reference (F1 or ?), centred in the window.
void draw_help_overlay(const UiFonts& fonts);

}  // namespace shadelab
