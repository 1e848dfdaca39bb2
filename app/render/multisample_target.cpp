#include "render/multisample_target.h"

#include "render/renderer.h"

#include <algorithm>

namespace shadelab {

MultisampleTarget::~MultisampleTarget() { release(); }

void MultisampleTarget::release() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
    framebuffer_ = color_ = depth_ = 0;
}

void MultisampleTarget::begin(glm::ivec2 size, int samples, GLuint destination) {
    destination_ = destination;
    size_ = size;
    GLint most = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &most);
    samples = std::min(samples, int(most));
    multisampled_ = samples > 1;
    if (!multisampled_) {
        glBindFramebuffer(GL_FRAMEBUFFER, destination_);
        return;
    }
    if (!framebuffer_ || samples != samples_ || size != allocated_size_) {
        release();
        samples_ = samples;
        allocated_size_ = size;
        glGenRenderbuffers(1, &color_);
        glBindRenderbuffer(GL_RENDERBUFFER, color_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, size.x, size.y);
        glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, size.x, size.y);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {  // draw without, then
            release();
            multisampled_ = false;
            glBindFramebuffer(GL_FRAMEBUFFER, destination_);
            return;
        }
    }
    resume();
}

void MultisampleTarget::resume() {
    if (multisampled_) glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

void MultisampleTarget::resolve(glm::ivec2 origin, glm::ivec2 size) {
    if (!multisampled_) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, destination_);
    const glm::ivec2 end = origin + size;
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(origin.x, origin.y, end.x, end.y, origin.x, origin.y, end.x, end.y, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, destination_);
}

glm::vec3 MultisampleTarget::read_pixel(glm::ivec2 gl_pixel) {
    resolve(gl_pixel, {1, 1});
    const glm::vec3 color = Renderer::read_pixel(gl_pixel);
    resume();
    return color;
}

}  // namespace shadelab
