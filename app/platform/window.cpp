#include "platform/window.h"

#include "core/atomic_file.h"
#include "core/params.h"
#include "core/png_io.h"
#include "render/gl.h"
#include "render/renderer.h"
#include "render/shader_program.h"
#include "ui/imgui_session.h"
#include "ui/lab_view.h"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdlib>
#include <imgui_impl_glfw.h>
#include <iostream>
#include <memory>

namespace shadelab {

bool display_available() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
        if (const char* value = std::getenv(name); value && *value) return true;
    return false;
}

namespace {

constexpr int kSettleFrames = 3;   // ImGui sizes auto-fitting windows over the first frames (as headless)

// Between fullscreen on the monitor the window is on (or the primary one) and the window size.
void toggle_fullscreen(GLFWwindow* window) {
    static int x = 100, y = 100, width = 1440, height = 900;   // the windowed placement to go back to
    if (glfwGetWindowMonitor(window)) {
        glfwSetWindowMonitor(window, nullptr, x, y, width, height, GLFW_DONT_CARE);
        return;
    }
    glfwGetWindowPos(window, &x, &y);
    glfwGetWindowSize(window, &width, &height);
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (!monitor) return;
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    glfwSetWindowMonitor(window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

// Every key press goes to the lab's queue as it happens (ImGui's backend passes keys on to this),
// so even a tap shorter than a frame counts. Ctrl+Q quits; F11 toggles fullscreen.
void record_key(GLFWwindow* window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL)) glfwSetWindowShouldClose(window, GLFW_TRUE);
    if (key == GLFW_KEY_F11) toggle_fullscreen(window);
    auto* queue = static_cast<std::vector<KeyPress>*>(glfwGetWindowUserPointer(window));
    if (queue) queue->push_back({key, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0});
}

void report_glfw_error(int code, const char* description) {
    std::cerr << "shadelab: GLFW error " << code << ": " << description << "\n";
}

GLFWwindow* open_window(glm::ivec2 size) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);   // HiDPI: the window keeps its size in points
    glfwWindowHint(GLFW_AUTO_ICONIFY, GLFW_FALSE);      // fullscreen on a projector stays up when focus moves
    return glfwCreateWindow(size.x, size.y, "ShadeLab", nullptr, nullptr);
}

}  // namespace

int run_window(LabState state, const WindowOptions& options) {
    glfwSetErrorCallback(report_glfw_error);
    if (!glfwInit()) return 1;
    GLFWwindow* window = open_window(options.size);
    if (!window) {
        std::cerr << "shadelab: cannot open an OpenGL 3.3 core window\n";
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.benchmark_frames > 0 ? 0 : 1);
    if (!gladLoadGL(glfwGetProcAddress)) {
        std::cerr << "shadelab: cannot load OpenGL 3.3 core functions\n";
        glfwDestroyWindow(window);
        glfwTerminate();
        return 1;
    }

    int status = 0;
    {
        float content_scale = 1.0f;
        glfwGetWindowContentScale(window, &content_scale, nullptr);
        ImGuiSession imgui(content_scale * options.look.ui_scale, options.look.theme);
        std::vector<KeyPress> key_queue;
        glfwSetWindowUserPointer(window, &key_queue);
        glfwSetKeyCallback(window, record_key);   // before ImGui's, which chains to it
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        try {
            LabView view(find_shader_directory(options.shaders));
            std::unique_ptr<LessonSession> lesson;
            if (options.lesson) {
                lesson = std::make_unique<LessonSession>(view, *options.lesson, options.lesson_options, state);
                for (const std::string& assignment : options.assignments) apply_assignment(state, assignment);
            }
            if (options.fullscreen) toggle_fullscreen(window);
            const auto start = std::chrono::steady_clock::now();
            int frames = 0;
            while (!glfwWindowShouldClose(window)) {
                glfwPollEvents();
                glm::ivec2 framebuffer;
                glfwGetFramebufferSize(window, &framebuffer.x, &framebuffer.y);
                if (framebuffer.x == 0 || framebuffer.y == 0) {   // minimised
                    glfwWaitEvents();
                    continue;
                }
                ImGui_ImplGlfw_NewFrame();
                imgui.new_frame();
                view.ui.keys_pressed.insert(view.ui.keys_pressed.end(), key_queue.begin(), key_queue.end());
                key_queue.clear();
                view.frame(state, framebuffer, imgui.fonts());
                imgui.render();
                if (!options.screenshot.empty() && ++frames == kSettleFrames) {
                    if (auto e = write_png(options.screenshot, Renderer::read_pixels(framebuffer))) {
                        std::cerr << "shadelab: " << *e << "\n";
                        status = 2;
                    }
                    break;
                }
                glfwSwapBuffers(window);
                if (options.benchmark_frames > 0 && ++frames == options.benchmark_frames) {
                    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                    std::cout << frames << " frames in " << seconds << " s: " << double(frames) / seconds
                              << " frames per second at " << framebuffer.x << "x" << framebuffer.y << "\n";
                    break;
                }
            }
        } catch (const ShaderError& e) {
            std::cerr << "shadelab: " << e.what() << "\n";
            status = 1;
        }
        ImGui_ImplGlfw_Shutdown();
        glfwSetWindowUserPointer(window, nullptr);
    }
    if (!options.save_state.empty())
        if (auto e = write_file_atomically(options.save_state, format_state(state))) {
            std::cerr << "shadelab: " << *e << "\n";
            status = 2;
        }
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

}  // namespace shadelab
