#include "ui/view_text.h"

#include "ui/imgui_color.h"
#include "ui/theme.h"

#include <cmath>

namespace shadelab {

void draw_haloed_text(ImDrawList* list, ImFont* font, float size, ImVec2 at, ImU32 color, const char* text,
                      float halo) {
    const ImU32 ring = (to_imu32(palette().view.label_halo) & ~IM_COL32_A_MASK) | (220u << IM_COL32_A_SHIFT);
    constexpr int kSteps = 12;
    for (int i = 0; i < kSteps; ++i) {
        const float a = 6.2831853f * float(i) / kSteps;
        list->AddText(font, size, ImVec2(at.x + halo * std::cos(a), at.y + halo * std::sin(a)), ring, text);
    }
    list->AddText(font, size, at, color, text);
}

void draw_view_box(ImDrawList* list, ImVec2 min, ImVec2 max, float rounding) {
    const ViewColors& c = palette().view;
    list->AddRectFilled(min, max, ImGui::ColorConvertFloat4ToU32(c.box), rounding);
    if (c.box_border.w > 0.0f) list->AddRect(min, max, ImGui::ColorConvertFloat4ToU32(c.box_border), rounding);
}

ImU32 view_box_text_color() { return ImGui::ColorConvertFloat4ToU32(palette().view.box_text); }

}  // namespace shadelab
