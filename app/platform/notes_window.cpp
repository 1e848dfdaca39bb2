#include "platform/notes_window.h"

#include "platform/monitors.h"
#include "render/gl.h"
#include "ui/keys.h"
#include "ui/presenter_notes.h"

#include <GLFW/glfw3.h>
#include <ctime>
#include <imgui_impl_glfw.h>
#include <iostream>
#include <utility>

namespace shadelab {

namespace {

constexpr int kWidth = 1280, kHeight = 720;  // in screen coordinates: a laptop's screen

// "14:05", the local time of day.
std::string clock_text() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char text[16];
    std::strftime(text, sizeof text, "%H:%M", &local);
    return text;
}

}  // namespace

std::unique_ptr<NotesWindow> NotesWindow::open(GLFWwindow* class_view, const ImGuiSession& class_imgui, float ui_scale,
                                               Theme theme, GLFWmonitor* avoid) {
    // The window hints of the class view's window still hold: OpenGL 3.3 core, scaled to the monitor.
    GLFWwindow* window = glfwCreateWindow(kWidth, kHeight, "ShadeLab notes", nullptr, nullptr);
    if (!window) {
        std::cerr << "shadelab: cannot open the window for the teacher notes\n";
        return nullptr;
    }
    if (GLFWmonitor* other = other_monitor(avoid)) {
        int x = 0, y = 0;
        glfwGetMonitorPos(other, &x, &y);
        glfwSetWindowPos(window, x + 40, y + 40);
    }
    std::unique_ptr<NotesWindow> notes(new NotesWindow(window, class_view, class_imgui));
    glfwMakeContextCurrent(window);
    glfwSwapInterval(0);  // the class view waits for vsync; this one must not add a second wait
    float content_scale = 1.0f;
    glfwGetWindowContentScale(window, &content_scale, nullptr);
    notes->imgui_ = std::make_unique<ImGuiSession>(content_scale * ui_scale, theme);
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    notes->make_class_view_current();
    return notes;
}

NotesWindow::NotesWindow(GLFWwindow* window, GLFWwindow* class_view, const ImGuiSession& class_imgui)
    : window_(window), class_view_(class_view), class_imgui_(class_imgui) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, record_key);
    glfwSetScrollCallback(window_, record_scroll);
}

NotesWindow::~NotesWindow() {
    if (imgui_) {
        glfwMakeContextCurrent(window_);
        imgui_->make_current();
        ImGui_ImplGlfw_Shutdown();
        imgui_.reset();
    }
    glfwDestroyWindow(window_);
    make_class_view_current();
}

bool NotesWindow::closed() const { return glfwWindowShouldClose(window_); }

std::vector<KeyPress> NotesWindow::take_step_keys() { return std::exchange(step_keys_, {}); }

void NotesWindow::record_key(GLFWwindow* window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS || (mods & GLFW_MOD_CONTROL)) return;
    auto* self = static_cast<NotesWindow*>(glfwGetWindowUserPointer(window));
    if (key == keys::kRight || key == keys::kLeft || key == keys::kPageDown || key == keys::kPageUp)
        self->step_keys_.push_back({key, false, false});
}

void NotesWindow::record_scroll(GLFWwindow* window, double, double y) {
    static_cast<NotesWindow*>(glfwGetWindowUserPointer(window))->wheel_ += float(y);
}

void NotesWindow::make_class_view_current() const {
    glfwMakeContextCurrent(class_view_);
    class_imgui_.make_current();
}

void NotesWindow::draw(const LessonPlayer* player) {
    const std::string title = presenter_notes_title(player);
    if (title != title_) glfwSetWindowTitle(window_, (title_ = title).c_str());
    glfwMakeContextCurrent(window_);
    imgui_->make_current();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    if (width > 0 && height > 0) {
        ImGui_ImplGlfw_NewFrame();
        ImGui::GetIO().MouseWheel += std::exchange(wheel_, 0.0f);
        imgui_->new_frame();
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
        draw_presenter_notes(player, clock_text(), elapsed, imgui_->fonts());
        glViewport(0, 0, width, height);
        const ImVec4 background = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
        glClearColor(background.x, background.y, background.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        imgui_->render();
        glfwSwapBuffers(window_);
    }
    make_class_view_current();
}

}  // namespace shadelab
