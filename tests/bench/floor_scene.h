// The bare floors' one scene: the least OpenGL 3.3 core that draws the picture of ShadeLab's default
// state, the UV sphere of the given tessellation lit per pixel (Phong lighting, one point light or
// the first N of ShadeLab's default lights summed, local viewer, in eye space) with back-face
// culling, into a framebuffer of `samples` samples per pixel resolved with one blit, as ShadeLab's
// view does. The floors (floor_window.cpp with GLFW, floor_headless.cpp with OSMesa) share with
// ShadeLab only the sphere generator (core's make_sphere) and the default lights' data; the shaders
// are their own, a few lines. They measure what the machine does for the picture, so
// `shadelab_versus_floor` can report ShadeLab as a ratio to them.
#pragma once
#include <glad/gl.h>
#include <glm/glm.hpp>
#include <string>

namespace floor_bench {

struct FloorOptions {
    glm::ivec2 size{1280, 720};
    int tessellation = 64;
    int samples = 4;                // 1: straight into the default framebuffer
    int lights = 1;                 // ShadeLab's first default lights (core/lab_state.h), summed
    int frames = 300;               // the window floor's
    std::string out = "floor.png";  // the headless floor's
};

// --size WxH, --tessellation N, --samples 1|4, --frames N, --lights 1..4, --out FILE; false after a message.
bool parse_floor_options(int argc, char** argv, FloorOptions& options);

// "gl: RENDERER, VERSION" of the current context, for the report's machine line.
void print_renderer();

class FloorScene {
public:
    // With the context current and GL loaded.
    explicit FloorScene(const FloorOptions& options);
    ~FloorScene();
    FloorScene(const FloorScene&) = delete;
    FloorScene& operator=(const FloorScene&) = delete;

    // One frame, left resolved in the default framebuffer.
    void draw();

private:
    glm::ivec2 size_;
    int samples_;
    GLuint program_ = 0, vertex_array_ = 0, buffers_[2] = {}, framebuffer_ = 0, renderbuffers_[2] = {};
    GLsizei index_count_ = 0;
};

}  // namespace floor_bench
