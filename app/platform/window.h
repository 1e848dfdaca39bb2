// The lab in a GLFW window: the same LabView as headless, with the mouse and keyboard coming in
// through Dear ImGui's GLFW backend.
#pragma once
#include "core/lab_state.h"
#include "ui/lesson_session.h"
#include "ui/theme.h"

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

struct WindowOptions {
    glm::ivec2 size{1440, 900};        // in screen coordinates; HiDPI scales the framebuffer
    int benchmark_frames = 0;          // > 0: render this many frames without vsync (after 3 untimed), print fps, exit
    std::filesystem::path shaders;     // empty: find_shader_directory()
    std::filesystem::path screenshot;  // set: after screenshot_after frames, save the window as PNG and exit
    int screenshot_after = 3;          // frames: by the third, ImGui's layout has settled (as headless)
    std::filesystem::path export_dir;  // where F12 and the View group save pictures
    std::filesystem::path save_state;  // set: write the final lab state there (key=value) on exit
    bool fullscreen = false;           // on the monitor (F11 toggles it)
    std::string monitor;               // --monitor N|NAME (platform/monitors.h); empty: the primary one
    bool presenter_notes = false;      // open the teacher notes in a second window (T toggles it)
    Look look;                         // multiplied by the monitor's content scale
    std::optional<Lesson> lesson;      // opened in the lesson pane
    LessonOptions lesson_options;
    std::vector<std::string> assignments;  // applied over the lesson's first step (--set)
};

bool display_available();  // DISPLAY or WAYLAND_DISPLAY is set

// Runs until the window is closed; returns the exit status (1 if no window could be opened, 2 for
// a monitor GLFW does not report).
int run_window(LabState state, const WindowOptions& options);

}  // namespace shadelab
