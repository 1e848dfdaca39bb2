#include "platform/window.h"

#include "core/atomic_file.h"
#include "core/message_text.h"
#include "core/params.h"
#include "core/png_io.h"
#include "core/recent_files.h"
#include "platform/monitors.h"
#include "platform/notes_window.h"
#include "render/gl.h"
#include "render/renderer.h"
#include "render/shader_program.h"
#include "ui/animation_export.h"
#include "ui/file_actions.h"
#include "ui/imgui_session.h"
#include "ui/lab_view.h"
#include "ui/picture_export.h"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <imgui_impl_glfw.h>
#include <iostream>
#include <memory>
#include <utility>

namespace shadelab {

bool display_available() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
        if (const char* value = std::getenv(name); value && *value) return true;
    return false;
}

namespace {

constexpr int kSettleFrames = 3;              // ImGui sizes auto-fitting windows over the first frames (as headless)
constexpr float kNotesUiScale = 1.25f;        // the teacher reads the notes at a glance, from arm's length
constexpr double kLessonWatchSeconds = 0.25;  // how often an idle window looks whether the lesson file changed

void report_glfw_error(int code, const char* description) {
    std::cerr << "shadelab: GLFW error " << code << ": " << description << "\n";
}

// The GLFW window with its OpenGL 3.3 core context, and what belongs to it: the key presses the
// lab has not seen yet, and the windowed placement to go back to from fullscreen.
class LabWindow {
public:
    // Opens it and makes its context current with the GL functions loaded; nullptr after a message.
    // monitor: where fullscreen goes (may be nullptr: none).
    static std::unique_ptr<LabWindow> open(glm::ivec2 size, bool vsync, GLFWmonitor* monitor);
    ~LabWindow() { glfwDestroyWindow(window_); }
    LabWindow(const LabWindow&) = delete;
    LabWindow& operator=(const LabWindow&) = delete;

    GLFWwindow* glfw() const { return window_; }
    GLFWmonitor* monitor() const { return monitor_; }
    // Between fullscreen on the monitor and the window's placement before it.
    void toggle_fullscreen();
    // The presses since the last call, in order.
    std::vector<KeyPress> take_key_presses() { return std::exchange(key_presses_, {}); }
    // The files dropped on the window since the last call, in order.
    std::vector<std::filesystem::path> take_drops() { return std::exchange(drops_, {}); }
    // Whether any input or window event (keys, mouse, focus, resize, exposure) came since the last call.
    bool take_event() { return std::exchange(event_, false); }

private:
    LabWindow(GLFWwindow* window, GLFWmonitor* monitor);
    static void record_key(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void record_drop(GLFWwindow* window, int count, const char** paths);
    static void note_event(GLFWwindow* window) {
        static_cast<LabWindow*>(glfwGetWindowUserPointer(window))->event_ = true;
    }

    GLFWwindow* window_;
    GLFWmonitor* monitor_;
    std::vector<KeyPress> key_presses_;
    std::vector<std::filesystem::path> drops_;
    bool event_ = true;                                   // the first frames are drawn
    glm::ivec2 windowed_position_{0}, windowed_size_{0};  // kept on the way to fullscreen
};

std::unique_ptr<LabWindow> LabWindow::open(glm::ivec2 size, bool vsync, GLFWmonitor* monitor) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window keeps its size in points
    glfwWindowHint(GLFW_AUTO_ICONIFY, GLFW_FALSE);     // fullscreen on a projector stays up when focus moves
    GLFWwindow* window = glfwCreateWindow(size.x, size.y, "ShadeLab", nullptr, nullptr);
    if (!window) {
        std::cerr << "shadelab: cannot open an OpenGL 3.3 core window\n";
        return nullptr;
    }
    std::unique_ptr<LabWindow> lab_window(new LabWindow(window, monitor));
    glfwMakeContextCurrent(window);
    glfwSwapInterval(vsync ? 1 : 0);
    if (!gladLoadGL(glfwGetProcAddress)) {
        std::cerr << "shadelab: cannot load OpenGL 3.3 core functions\n";
        return nullptr;
    }
    return lab_window;
}

LabWindow::LabWindow(GLFWwindow* window, GLFWmonitor* monitor) : window_(window), monitor_(monitor) {
    glfwSetWindowUserPointer(window_, this);
    // Before ImGui's backend is installed, which chains to the callbacks it replaces.
    glfwSetKeyCallback(window_, record_key);
    glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned) { note_event(w); });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int, int, int) { note_event(w); });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double) { note_event(w); });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double, double) { note_event(w); });
    glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int) { note_event(w); });
    glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int) { note_event(w); });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { note_event(w); });
    glfwSetWindowRefreshCallback(window_, note_event);
    glfwSetDropCallback(window_, record_drop);
}

void LabWindow::toggle_fullscreen() {
    if (glfwGetWindowMonitor(window_)) {
        glfwSetWindowMonitor(window_, nullptr, windowed_position_.x, windowed_position_.y, windowed_size_.x,
                             windowed_size_.y, GLFW_DONT_CARE);
        return;
    }
    glfwGetWindowPos(window_, &windowed_position_.x, &windowed_position_.y);
    glfwGetWindowSize(window_, &windowed_size_.x, &windowed_size_.y);
    if (!monitor_) return;
    const GLFWvidmode* mode = glfwGetVideoMode(monitor_);
    glfwSetWindowMonitor(window_, monitor_, 0, 0, mode->width, mode->height, mode->refreshRate);
}

// Every key press goes to the queue as it happens (ImGui's backend passes keys on to this), so
// even a tap shorter than a frame counts. Ctrl+Q quits; F11 toggles fullscreen.
void LabWindow::record_key(GLFWwindow* window, int key, int, int action, int mods) {
    note_event(window);
    if (action != GLFW_PRESS) return;
    auto* self = static_cast<LabWindow*>(glfwGetWindowUserPointer(window));
    if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL)) glfwSetWindowShouldClose(window, GLFW_TRUE);
    if (key == GLFW_KEY_F11) self->toggle_fullscreen();
    self->key_presses_.push_back({key, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0});
}

void LabWindow::record_drop(GLFWwindow* window, int count, const char** paths) {
    note_event(window);
    auto* self = static_cast<LabWindow*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) self->drops_.emplace_back(paths[i]);
}

// Files dropped on the window, or chosen from the recent ones: each opened (ui/file_actions.h), a
// lesson in a new lesson pane (where the student left off), and what happened said in the caption.
void open_requested_files(LabWindow& window, LabView& view, LabState& state, std::unique_ptr<LessonSession>& lesson,
                          const WindowOptions& options) {
    std::vector<std::filesystem::path> files = window.take_drops();
    for (std::filesystem::path& file : std::exchange(view.ui.files.to_open, {})) files.push_back(std::move(file));
    LessonOptions lesson_options = options.lesson_options;
    lesson_options.step.reset();
    for (const std::filesystem::path& file : files) {
        open_file(file, state, view.ui.files, [&](Lesson opened) {
            lesson.reset();  // its pane leaves the view before the new one comes
            lesson = std::make_unique<LessonSession>(view, std::move(opened), lesson_options, state);
        });
        view.ui.caption = {view.ui.files.message, kExportCaptionSeconds};
    }
}

// One frame of the lab into the window's framebuffer (not yet shown).
void draw_frame(LabWindow& window, ImGuiSession& imgui, LabView& view, LabState& state, glm::ivec2 framebuffer) {
    ImGui_ImplGlfw_NewFrame();
    imgui.new_frame();
    const std::vector<KeyPress> presses = window.take_key_presses();
    view.ui.keys_pressed.insert(view.ui.keys_pressed.end(), presses.begin(), presses.end());
    view.frame(state, framebuffer, imgui.fonts());
    imgui.render(view.panel_backdrop());
}

void print_frame_rate(int frames, std::chrono::steady_clock::time_point start, glm::ivec2 framebuffer) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << frames << " frames in " << seconds << " s: " << double(frames) / seconds << " frames per second at "
              << framebuffer.x << "x" << framebuffer.y << "\n";
}

// The teacher notes window: opened or closed on request (T, --presenter-notes), gone when its close
// button is pressed; the step keys pressed in it go to the class view as if pressed there. Whether
// any of that happened (the class view then has something to draw).
bool update_notes(std::unique_ptr<NotesWindow>& notes, const LabWindow& window, const ImGuiSession& imgui,
                  UiState& ui) {
    bool changed = false;
    if (std::exchange(ui.presenter_notes_request, false)) {
        if (notes) notes.reset();
        else notes = NotesWindow::open(window.glfw(), imgui, kNotesUiScale, ui.theme, window.monitor());
        changed = true;
    }
    if (notes && notes->closed()) {
        notes.reset();
        changed = true;
    }
    if (!notes) return changed;
    const std::vector<KeyPress> keys = notes->take_step_keys();
    ui.keys_pressed.insert(ui.keys_pressed.end(), keys.begin(), keys.end());
    return changed || !keys.empty();
}

// F12 or the View group's buttons: the picture or the animation is drawn offscreen after this
// frame (whose pixels are already in the back buffer), and the caption says where it went.
void export_view(LabView& view, const LabState& state, glm::ivec2 framebuffer, const WindowOptions& options) {
    const std::filesystem::path shaders = find_shader_directory(options.shaders);
    const ExportResult result = view.ui.exporting.requested
                                    ? export_picture(state, view, framebuffer, shaders, std::time(nullptr))
                                    : export_animation(state, view, framebuffer, shaders, std::time(nullptr));
    view.ui.exporting.requested = view.ui.recording.requested = false;
    view.ui.caption = {result.message, kExportCaptionSeconds};
    (result.saved ? std::cout : std::cerr) << "shadelab: " << result.message << std::endl;
}

// Frames until the window closes, the screenshot is written or the benchmark has run; the exit status.
// A frame is drawn for each event, for kSettleFrames after it (ImGui settles layout and hovering
// over a few frames) and while a caption is on screen; otherwise the loop sleeps in glfwWaitEvents,
// so a window where nothing changes draws nothing. The notes window's clock wakes it once a second;
// with a lesson open it wakes four times a second to look whether the file changed (hot reload).
// The benchmark, and a window that takes a screenshot after N frames, draw every frame.
int run_frames(LabWindow& window, ImGuiSession& imgui, LabView& view, LabState& state,
               std::unique_ptr<LessonSession>& lesson, const WindowOptions& options) {
    auto start = std::chrono::steady_clock::now();
    int frames = 0;
    int frames_since_event = 0;
    std::unique_ptr<NotesWindow> notes;
    while (!glfwWindowShouldClose(window.glfw())) {
        const bool settling = frames_since_event < kSettleFrames || view.ui.caption.seconds_left > 0.0f;
        const bool counting = options.benchmark_frames > 0 || !options.screenshot.empty();  // frames are due
        const bool watching = !counting && !settling && !notes &&
                              lesson != nullptr;  // only to see the lesson file change
        if (counting || settling) glfwPollEvents();
        else if (notes) glfwWaitEventsTimeout(1.0);
        else if (watching) glfwWaitEventsTimeout(kLessonWatchSeconds);
        else glfwWaitEvents();
        const bool notes_changed = update_notes(notes, window, imgui, view.ui);
        const bool lesson_changed = lesson && lesson->lesson_file_changed();
        if (window.take_event() || notes_changed || lesson_changed) frames_since_event = 0;
        else if (watching) continue;  // nothing happened: nothing to draw
        glm::ivec2 framebuffer;
        glfwGetFramebufferSize(window.glfw(), &framebuffer.x, &framebuffer.y);
        if (framebuffer.x == 0 || framebuffer.y == 0) {  // minimised
            glfwWaitEvents();
            continue;
        }
        open_requested_files(window, view, state, lesson, options);
        draw_frame(window, imgui, view, state, framebuffer);
        ++frames;
        ++frames_since_event;
        if (view.ui.exporting.requested || view.ui.recording.requested) export_view(view, state, framebuffer, options);
        if (!options.screenshot.empty() && frames == options.screenshot_after) {
            const auto error = write_png(options.screenshot, Renderer::read_pixels(framebuffer));
            if (error) std::cerr << "shadelab: " << *error << "\n";
            return error ? 2 : 0;
        }
        glfwSwapBuffers(window.glfw());
        if (notes) notes->draw(lesson ? &lesson->player() : nullptr);
        // The benchmark times the frames after the settling ones, which also compile the shaders.
        if (frames == kSettleFrames) start = std::chrono::steady_clock::now();
        if (options.benchmark_frames > 0 && frames == kSettleFrames + options.benchmark_frames) {
            print_frame_rate(options.benchmark_frames, start, framebuffer);
            return 0;
        }
    }
    return 0;
}

// The lab in the open window: ImGui on it, the view, the lesson if there is one; the exit status.
int run_lab(LabWindow& window, LabState& state, const WindowOptions& options) {
    float content_scale = 1.0f;
    glfwGetWindowContentScale(window.glfw(), &content_scale, nullptr);
    ImGuiSession imgui(content_scale * options.look.ui_scale.value_or(1.0f), options.look.theme);
    ImGui_ImplGlfw_InitForOpenGL(window.glfw(), true);
    int status = 0;
    try {
        LabView view(find_shader_directory(options.shaders));
        view.ui.theme = options.look.theme;
        view.ui.antialiasing = options.look.antialiasing;
        view.ui.exporting.folder = options.export_dir;
        if (const auto recent = default_recent_files_path()) load_recent_files(*recent, view.ui.files);
        std::unique_ptr<LessonSession> lesson;
        if (options.lesson) {
            lesson = std::make_unique<LessonSession>(view, *options.lesson, options.lesson_options, state);
            for (const std::string& assignment : options.assignments) apply_assignment(state, assignment);
        }
        if (options.fullscreen) window.toggle_fullscreen();
        view.ui.presenter_notes_request = options.presenter_notes;
        status = run_frames(window, imgui, view, state, lesson, options);
    } catch (const ShaderError& e) {
        std::cerr << "shadelab: " << e.what() << "\n";
        status = 1;
    }
    ImGui_ImplGlfw_Shutdown();
    return status;
}

}  // namespace

int run_window(LabState state, const WindowOptions& options) {
    glfwSetErrorCallback(report_glfw_error);
    if (!glfwInit()) return 1;
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (!options.monitor.empty()) {
        std::string error;
        monitor = find_monitor(options.monitor, error);
        if (!monitor) {
            std::cerr << "shadelab: " << escape_controls(error) << "\n";
            glfwTerminate();
            return 2;
        }
    }
    int status = 1;
    if (const auto window = LabWindow::open(options.size, options.benchmark_frames == 0, monitor)) {
        status = run_lab(*window, state, options);
        if (!options.save_state.empty())
            if (auto e = write_file_atomically(options.save_state, format_state(state))) {
                std::cerr << "shadelab: " << *e << "\n";
                status = 2;
            }
    }
    glfwTerminate();
    return status;
}

}  // namespace shadelab
