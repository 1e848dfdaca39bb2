// A script's mouse and keys, fed to the headless lab the way the window feeds GLFW's: the mouse
// through ImGui's IO (io.MousePos, io.MouseDown, io.MouseWheel, io.KeyShift), the keys into the
// LabView's key queue. Each function runs the frames its action has (tests/scripts/README.md).
#pragma once
#include "cli/script_actions.h"
#include "platform/headless_lab.h"

namespace shadelab {

void click(HeadlessLab& lab, LabState& state, const Click& click);
void drag(HeadlessLab& lab, LabState& state, const DragMouse& drag);
void scroll(HeadlessLab& lab, LabState& state, const Scroll& scroll);
void press_keys(HeadlessLab& lab, LabState& state, const PressKeys& keys);

}  // namespace shadelab
