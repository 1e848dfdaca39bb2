// The lab's colours (linear RGB in glm) as ImGui takes them: for widgets, and packed for draw lists.
#pragma once
#include <glm/glm.hpp>
#include <imgui.h>

namespace shadelab {

inline ImVec4 to_imvec4(glm::vec3 rgb) { return ImVec4(rgb.x, rgb.y, rgb.z, 1.0f); }
inline ImU32 to_imu32(glm::vec3 rgb) { return ImGui::ColorConvertFloat4ToU32(to_imvec4(rgb)); }

}  // namespace shadelab
