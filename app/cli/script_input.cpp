#include "cli/script_input.h"

#include <imgui.h>

namespace shadelab {

namespace {

int button_index(MouseButton button) {
    return button == MouseButton::Right ? ImGuiMouseButton_Right : ImGuiMouseButton_Left;
}

// ImGui's IO is in points; scripts speak framebuffer pixels, as the window's mouse does.
void move_mouse(HeadlessLab& lab, glm::vec2 pixel) {
    const float pixels_per_point = lab.view().info().pixels_per_point > 0.0f ? lab.view().info().pixels_per_point
                                                                             : 1.0f;
    ImGui::GetIO().MousePos = ImVec2(pixel.x / pixels_per_point, pixel.y / pixels_per_point);
}

// The mouse first moves there without a button, as a real one does, so ImGui knows what it hovers
// before the press.
void hover(HeadlessLab& lab, LabState& state, glm::vec2 pixel) {
    move_mouse(lab, pixel);
    lab.frame(state);
}

void set_button(MouseButton button, bool down) { ImGui::GetIO().MouseDown[button_index(button)] = down; }

}  // namespace

void click(HeadlessLab& lab, LabState& state, const Click& c) {
    hover(lab, state, c.at);
    set_button(c.button, true);
    lab.frame(state);
    set_button(c.button, false);
    lab.frame(state);
}

void drag(HeadlessLab& lab, LabState& state, const DragMouse& d) {
    ImGuiIO& io = ImGui::GetIO();
    hover(lab, state, d.from);
    io.KeyShift = d.shift;  // held for the whole drag: shift + left drag pans
    set_button(d.button, true);
    lab.frame(state);
    for (int i = 1; i <= d.steps; ++i) {
        move_mouse(lab, d.from + (d.to - d.from) * (float(i) / float(d.steps)));
        lab.frame(state);
    }
    set_button(d.button, false);
    lab.frame(state);
    io.KeyShift = false;
}

void scroll(HeadlessLab& lab, LabState& state, const Scroll& s) {
    glm::vec2 at;
    if (s.at) {
        at = *s.at;
    } else {  // the middle of the 3D view (Viewport has a bottom-left origin)
        const FrameInfo& info = lab.view().info();
        at = glm::vec2(float(info.view.origin.x) + 0.5f * float(info.view.size.x),
                       float(info.framebuffer_size.y - info.view.origin.y) - 0.5f * float(info.view.size.y));
    }
    hover(lab, state, at);
    ImGuiIO& io = ImGui::GetIO();
    io.MouseWheel = s.wheel;
    lab.frame(state);
    io.MouseWheel = 0.0f;  // a wheel turn lasts one frame
}

void press_keys(HeadlessLab& lab, LabState& state, const PressKeys& k) {
    // One frame a key: two presses of a toggle (Tab Tab) in one frame would count once.
    for (const KeyPress& press : k.keys) {
        lab.view().ui.keys_pressed.push_back(press);
        lab.frame(state);
    }
}

}  // namespace shadelab
