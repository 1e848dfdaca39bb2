// What the user interface itself remembers between frames (not part of the lab state: a lesson
// or a saved state never sets it).
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace shadelab {

// A key pressed since the last frame (the key codes of ui/keys.h). The platform collects them as
// they happen, so a tap shorter than a frame still counts; ImGui 1.86 only sees keys held down.
struct KeyPress {
    int key = 0;
    bool shift = false;
    bool ctrl = false;
};

enum class Drag { None, Orbit, Pan, MovePick, SplitDivider };

struct UiState {
    bool show_panel = true;
    bool show_help = false;
    float panel_width = 380.0f;   // in points (before the UI scale)
    Drag drag = Drag::None;
    glm::vec2 drag_last{0.0f};    // framebuffer pixels
    std::string obj_path_field;   // the mesh path being typed in the panel
    std::vector<KeyPress> keys_pressed;   // filled by the platform, used and cleared by each frame
};

}  // namespace shadelab
