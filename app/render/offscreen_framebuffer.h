// A framebuffer of its own size in the current context (colour and depth), to draw a picture at
// another resolution than the window's: an export draws the lab's frame into it and reads it back.
#pragma once
#include "core/image.h"
#include "render/gl.h"

#include <glm/glm.hpp>

namespace shadelab {

class OffscreenFramebuffer {
public:
    // Throws std::runtime_error when the GL cannot make a complete framebuffer of that size.
    explicit OffscreenFramebuffer(glm::ivec2 size);
    ~OffscreenFramebuffer();
    OffscreenFramebuffer(const OffscreenFramebuffer&) = delete;
    OffscreenFramebuffer& operator=(const OffscreenFramebuffer&) = delete;

    GLuint id() const { return framebuffer_; }
    glm::ivec2 size() const { return size_; }
    Image read_pixels() const;  // rows top to bottom; leaves the framebuffer bound

private:
    void release();

    GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
    glm::ivec2 size_;
};

}  // namespace shadelab
