// The teacher notes in a second GLFW window, for the teacher's own screen while the projector
// shows the class view (ui/presenter_notes.h draws them). It has its own OpenGL context and its
// own Dear ImGui context (ImGuiSession): Dear ImGui 1.86 has no multi-viewport outside its docking
// branch, and its backends keep their data per ImGui context, so one context per window is what
// they support. The OpenGL context is not shared with the class view's: ImGui's OpenGL3 backend
// makes its font texture and buffers per context anyway, and vertex arrays are never shared. The
// GLFW backend's callbacks would feed whichever ImGui context is current, so this window installs
// none (ImGui polls its mouse) and takes its keys and its mouse wheel itself: the step keys are
// passed on to the class view, where they move the lesson as if pressed there; the wheel scrolls
// long notes.
#pragma once
#include "lessons/lesson_player.h"
#include "ui/imgui_session.h"
#include "ui/ui_state.h"

#include <chrono>
#include <memory>
#include <vector>

struct GLFWwindow;
struct GLFWmonitor;

namespace shadelab {

class NotesWindow {
public:
    // Opens it on avoid's other monitor when there is one, else as a window of its own; leaves the
    // class view's OpenGL and ImGui contexts current. nullptr after a message.
    static std::unique_ptr<NotesWindow> open(GLFWwindow* class_view, const ImGuiSession& class_imgui, float ui_scale,
                                             Theme theme, GLFWmonitor* avoid);
    ~NotesWindow();
    NotesWindow(const NotesWindow&) = delete;
    NotesWindow& operator=(const NotesWindow&) = delete;

    bool closed() const;  // its close button was pressed
    // The step keys (→ ← PgDn PgUp) pressed in it since the last call, for the class view.
    std::vector<KeyPress> take_step_keys();
    // Draws and shows one frame of the notes; then the class view's contexts are current again.
    void draw(const LessonPlayer* player);

private:
    NotesWindow(GLFWwindow* window, GLFWwindow* class_view, const ImGuiSession& class_imgui);
    static void record_key(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void record_scroll(GLFWwindow* window, double x, double y);
    void make_class_view_current() const;

    GLFWwindow* window_;
    GLFWwindow* class_view_;
    const ImGuiSession& class_imgui_;
    std::unique_ptr<ImGuiSession> imgui_;
    std::vector<KeyPress> step_keys_;
    float wheel_ = 0.0f;  // the wheel's turns since the last frame, for this window's ImGui
    std::chrono::steady_clock::time_point opened_ = std::chrono::steady_clock::now();
    std::string title_;
};

}  // namespace shadelab
