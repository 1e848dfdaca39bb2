#include "ui/interaction.h"

#include "core/camera_control.h"
#include "core/compare.h"
#include "core/params.h"
#include "ui/keys.h"

#include <algorithm>
#include <imgui.h>
#include <variant>

namespace shadelab {

namespace {

constexpr float kOrbitDegreesPerPixel = 0.3f;
constexpr float kZoomPerWheelStep = 0.9f;
constexpr float kDividerGrabPixels = 8.0f;

// An enum parameter's next value, after the last the first again (the table knows how many).
void next_word(LabState& s, const char* name) {
    const Param& p = *find_param(name);
    const EnumAccess& access = std::get<EnumAccess>(p.access);
    access.set(s, (access.get(s) + 1) % int(p.words.size()));
}

void handle_keys(LabState& s, UiState& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    const std::vector<KeyPress> presses = std::move(ui.keys_pressed);
    ui.keys_pressed.clear();
    if (io.WantTextInput) return;  // typing in a field (which has its own Ctrl+Z)
    for (const KeyPress& p : presses) {
        if (!p.ctrl) continue;
        if (p.key == keys::letter('z') && !p.shift) ui.history.undo(s);
        if ((p.key == keys::letter('z') && p.shift) || p.key == keys::letter('y')) ui.history.redo(s);
    }
    const auto pressed = [&](int key) {
        return std::any_of(presses.begin(), presses.end(), [&](const KeyPress& p) { return p.key == key && !p.ctrl; });
    };
    const bool question_mark = std::any_of(presses.begin(), presses.end(),
                                           [](const KeyPress& p) { return p.key == keys::kSlash && p.shift; });
    if (pressed(keys::digit('1'))) s.shading = Shading::Flat;
    if (pressed(keys::digit('2'))) s.shading = Shading::Gouraud;
    if (pressed(keys::digit('3'))) s.shading = Shading::Phong;
    if (pressed(keys::letter('b'))) next_word(s, "lighting");
    if (pressed(keys::letter('v'))) next_word(s, "viewer");
    if (pressed(keys::letter('s'))) {  // object, world, eye, clip: the spaces lessons 07 and 08 step through
        next_word(s, "space");
        if (s.space == Space::Tangent) next_word(s, "space");  // picked in the panel (it needs a map to show)
    }
    if (pressed(keys::letter('n'))) next_word(s, "normal_transform");
    if (pressed(keys::letter('h'))) s.show.heatmap = !s.show.heatmap;
    if (s.compare.what != Compare::Off) ui.last_compare = s.compare.what;
    if (pressed(keys::letter('d'))) s.compare.what = s.compare.what == Compare::Off ? ui.last_compare : Compare::Off;
    if (pressed(keys::letter('o'))) s.show.observer = !s.show.observer;
    if (pressed(keys::letter('c'))) s.show.code = !s.show.code;
    if (pressed(keys::letter('r'))) {
        s.camera = Camera{};
        ui.framing.follow = true;
    }
    if (pressed(keys::kTab)) ui.show_panel = !ui.show_panel;
    if (pressed(keys::letter('l'))) ui.show_side_pane = !ui.show_side_pane;
    if (pressed(keys::letter('t'))) ui.presenter_notes_request = true;
    // A presenter remote sends page up and down.
    for (const KeyPress& p : presses) {
        if (p.ctrl) continue;
        if (p.key == keys::kRight || p.key == keys::kPageDown) ++ui.step_request;
        if (p.key == keys::kLeft || p.key == keys::kPageUp) --ui.step_request;
    }
    if (pressed(keys::kF1) || question_mark) ui.show_help = !ui.show_help;
    if (pressed(keys::kF12)) ui.exporting.requested = true;
    if (pressed(keys::kEscape)) {
        if (ui.show_help) ui.show_help = false;
        else s.pick.active = false;
    }
}

bool inside(const FrameInfo& info, glm::vec2 pixel) {
    const glm::vec2 top_left = info.view_top_left(), bottom_right = top_left + glm::vec2(info.view.size);
    return pixel.x >= top_left.x && pixel.x < bottom_right.x && pixel.y >= top_left.y && pixel.y < bottom_right.y;
}

}  // namespace

const std::vector<Shortcut>& shortcuts() {
    static const std::vector<Shortcut> list{
        {"left drag", "orbit the camera (on the surface: move the picked point)"},
        {"click", "pick a point on the surface"},
        {"right drag, shift + left drag", "pan"},
        {"wheel", "zoom"},
        {"1  2  3", "flat, Gouraud, Phong shading"},
        {"B", "Phong / Blinn-Phong lighting"},
        {"V", "infinite / local viewer"},
        {"S", "next lighting space"},
        {"N", "next normal transform"},
        {"H", "angle-error heatmap"},
        {"D", "compare view on / off (the last comparison; the Compare group picks it)"},
        {"O", "watch from the side: see the eye and where v points"},
        {"C", "the code behind the picture: the GLSL that runs, term by term, and the C++ normal matrix"},
        {"R", "reset the view"},
        {"→  ←  PgDn  PgUp", "next / previous lesson step (a presenter remote)"},
        {"L", "hide / show the lesson"},
        {"T", "teacher notes in a second window, for your own screen (in the window)"},
        {"Tab", "hide / show the panels"},
        {"Esc", "clear the pick"},
        {"Ctrl+Z  Ctrl+Shift+Z", "undo / redo a change (Ctrl+Y redoes too)"},
        {"F1  ?", "this help"},
        {"F11", "fullscreen (in the window)"},
        {"F12", "save a picture of the view (in the window; size and panes: the View group)"},
        {"Ctrl+Q", "quit"},
    };
    return list;
}

void handle_input(LabState& s, UiState& ui, const FrameInfo& info,
                  const std::function<std::optional<PickHit>(glm::vec2)>& pick_at) {
    handle_keys(s, ui);
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse = glm::vec2(io.MousePos.x, io.MousePos.y) * info.pixels_per_point;
    const bool free = !io.WantCaptureMouse && inside(info, mouse);

    if (ui.drag == Drag::None && free) {
        const bool left = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
        const bool pan = ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
                         ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || (left && io.KeyShift);
        if (pan) {
            ui.drag = Drag::Pan;
        } else if (left && band_count(s) == 2 &&  // three bands meet at fixed thirds
                   std::abs(mouse.x - compare_divider_x(s, info.view, info.viewer)) <= kDividerGrabPixels) {
            ui.drag = Drag::CompareDivider;
        } else if (left) {
            ui.drag = pick_at(mouse) ? Drag::MovePick : Drag::Orbit;
        }
        ui.drag_last = mouse;
        if (free && io.MouseWheel != 0.0f) {
            s.camera = zoom(s.camera, std::pow(kZoomPerWheelStep, io.MouseWheel));
            ui.framing.follow = false;  // the camera is the user's now: the framing keeps still
        }
    }
    if (ui.drag == Drag::None) return;

    const glm::vec2 delta = mouse - ui.drag_last;
    ui.drag_last = mouse;
    switch (ui.drag) {
        case Drag::Orbit:
            if (delta == glm::vec2(0.0f)) break;
            s.camera = orbit(s.camera, -delta.x * kOrbitDegreesPerPixel, delta.y * kOrbitDegreesPerPixel);
            ui.framing.follow = false;
            break;
        case Drag::Pan:
            if (delta == glm::vec2(0.0f)) break;
            s.camera = pan(s.camera, -delta.x / float(info.view.size.y), delta.y / float(info.view.size.y));
            ui.framing.follow = false;
            break;
        case Drag::MovePick:
            if (const auto hit = pick_at(mouse)) s.pick = Pick{true, hit->object_position};
            break;
        case Drag::CompareDivider:
            s.compare.divider = divider_drawn_at(s, info.viewer, info.view.aspect(),
                                                 (mouse.x - float(info.view.origin.x)) / float(info.view.size.x));
            break;
        case Drag::None: break;
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
        !ImGui::IsMouseDown(ImGuiMouseButton_Middle))
        ui.drag = Drag::None;
}

}  // namespace shadelab
