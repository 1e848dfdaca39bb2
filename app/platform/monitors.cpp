#include "platform/monitors.h"

#include "core/message_text.h"

#include <GLFW/glfw3.h>

namespace shadelab {

namespace {

std::string describe(int index, GLFWmonitor* monitor) {
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    std::string text = std::to_string(index + 1) + " " + in_quotes(glfwGetMonitorName(monitor));
    if (mode) text += " " + std::to_string(mode->width) + "x" + std::to_string(mode->height);
    if (monitor == glfwGetPrimaryMonitor()) text += " (primary)";
    return text;
}

}  // namespace

GLFWmonitor* find_monitor(const std::string& name_or_number, std::string& error) {
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    for (int i = 0; i < count; ++i)
        if (name_or_number == std::to_string(i + 1) || name_or_number == glfwGetMonitorName(monitors[i]))
            return monitors[i];
    std::string list;
    for (int i = 0; i < count; ++i) list += (i ? ", " : "") + describe(i, monitors[i]);
    error = "--monitor " + in_quotes(name_or_number) + " is not accepted: " +
            (count == 0 ? std::string("GLFW reports no monitor")
                        : "expected a number from 1 to " + std::to_string(count) + " or a name; GLFW reports " + list);
    return nullptr;
}

GLFWmonitor* other_monitor(GLFWmonitor* monitor) {
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    for (int i = 0; i < count; ++i)
        if (monitors[i] != monitor) return monitors[i];
    return nullptr;
}

}  // namespace shadelab
