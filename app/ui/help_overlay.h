#pragma once
#include "ui/imgui_session.h"

namespace shadelab {

// The keyboard and mouse reference (F1 or ?), centred over the view.
void draw_help_overlay(const UiFonts& fonts);

}  // namespace shadelab
