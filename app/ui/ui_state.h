// What the user interface itself remembers between frames (not part of the lab state: a lesson
// or a saved state never sets it).
#pragma once
#include <glm/glm.hpp>
#include <string>

namespace shadelab {

enum class Drag { None, Orbit, Pan, MovePick, SplitDivider };

struct UiState {
    bool show_panel = true;
    bool show_help = false;
    float panel_width = 380.0f;   // in points (before the UI scale)
    Drag drag = Drag::None;
    glm::vec2 drag_last{0.0f};    // framebuffer pixels
    std::string obj_path_field;   // the mesh path being typed in the panel
};

}  // namespace shadelab
