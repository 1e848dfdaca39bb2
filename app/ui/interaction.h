// The mouse and keyboard of the 3D view, read from ImGui's IO (filled by the GLFW backend in
// the window, or by scripted input headless): orbit, pan, zoom, pick, and the shortcuts.
#pragma once
#include "core/picking.h"
#include "ui/frame_info.h"
#include "ui/ui_state.h"

#include <functional>
#include <optional>

namespace shadelab {

struct Shortcut {
    const char* keys;
    const char* action;
};
const std::vector<Shortcut>& shortcuts();  // for the help overlay

// pick_at: the surface hit under a framebuffer pixel (top-left origin), if any.
void handle_input(LabState& state, UiState& ui, const FrameInfo& info,
                  const std::function<std::optional<PickHit>(glm::vec2)>& pick_at);

}  // namespace shadelab
