// The monitors GLFW reports, for `--present --monitor N|NAME`: the class view goes fullscreen on
// the one named, the teacher notes (platform/notes_window.h) on another when there is one.
#pragma once
#include <string>

struct GLFWmonitor;

namespace shadelab {

// N counts from 1 in GLFW's order (the primary monitor first); NAME is GLFW's name for it.
// nullptr when none matches, with error saying so and listing every monitor
// ("1 'HDMI-1' 1920x1080 (primary), 2 'eDP-1' 1280x800"). Needs glfwInit().
GLFWmonitor* find_monitor(const std::string& name_or_number, std::string& error);

// A monitor other than this one, or nullptr when there is only one.
GLFWmonitor* other_monitor(GLFWmonitor* monitor);

}  // namespace shadelab
