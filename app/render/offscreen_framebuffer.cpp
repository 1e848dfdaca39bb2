#include "render/offscreen_framebuffer.h"

#include "render/renderer.h"

#include <stdexcept>
#include <string>

namespace shadelab {

OffscreenFramebuffer::OffscreenFramebuffer(glm::ivec2 size) : size_(size) {
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size.x, size.y);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!complete) {
        release();
        throw std::runtime_error("the OpenGL driver cannot draw a " + std::to_string(size.x) + "x" +
                                 std::to_string(size.y) + " picture offscreen");
    }
}

OffscreenFramebuffer::~OffscreenFramebuffer() { release(); }

void OffscreenFramebuffer::release() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
    framebuffer_ = color_ = depth_ = 0;
}

Image OffscreenFramebuffer::read_pixels() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    return Renderer::read_pixels(size_);
}

}  // namespace shadelab
