// The bare window floor: GLFW, an OpenGL 3.3 core context without vsync, and FloorScene drawn
// --frames times after 3 untimed ones, each swapped; it prints the frame rate as
// `shadelab --benchmark-frames` does.
#include "floor_scene.h"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>

int main(int argc, char** argv) {
    floor_bench::FloorOptions options;
    if (!floor_bench::parse_floor_options(argc, argv, options)) return 2;
    if (!glfwInit()) return 1;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(options.size.x, options.size.y, "floor", nullptr, nullptr);
    if (!window) return 1;
    glfwMakeContextCurrent(window);
    glfwSwapInterval(0);
    if (!gladLoadGL(glfwGetProcAddress)) return 1;
    {
        floor_bench::FloorScene scene(options);
        constexpr int kUntimed = 3;  // as shadelab's benchmark: the first frames compile the shaders
        auto start = std::chrono::steady_clock::now();
        for (int frame = 0; frame < kUntimed + options.frames && !glfwWindowShouldClose(window); ++frame) {
            if (frame == kUntimed) start = std::chrono::steady_clock::now();
            glfwPollEvents();
            scene.draw();
            glfwSwapBuffers(window);
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("%d frames in %g s: %g frames per second at %dx%d\n", options.frames, seconds,
                    options.frames / seconds, options.size.x, options.size.y);
        floor_bench::print_renderer();
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}
