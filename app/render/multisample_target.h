// Antialiasing: the 3D view is drawn into a multisampled framebuffer and resolved (one blit) into
// the framebuffer that is shown or read back: the window's, OSMesa's, or any other the caller
// names (an export at another resolution only needs a framebuffer of its own size). Edges and
// lines get their coverage averaged over the samples; inside a triangle every sample has the
// one colour the fragment shader computed at the pixel centre, so the lighting is unchanged.
#pragma once
#include "render/gl.h"

#include <glm/glm.hpp>

namespace shadelab {

constexpr int kAntialiasingSamples = 4;  // llvmpipe's most, and plenty for edges and thin lines

class MultisampleTarget {
public:
    MultisampleTarget() = default;
    ~MultisampleTarget();
    MultisampleTarget(const MultisampleTarget&) = delete;
    MultisampleTarget& operator=(const MultisampleTarget&) = delete;

    // Binds, for drawing and reading, a framebuffer of size with `samples` samples per pixel (at
    // most GL_MAX_SAMPLES), or with samples <= 1 destination itself: then resolving does nothing.
    void begin(glm::ivec2 size, int samples, GLuint destination = 0);
    // Resolves the rectangle (GL window coordinates) into the destination, and binds it.
    void resolve(glm::ivec2 origin, glm::ivec2 size);
    void resolve_all() { resolve({0, 0}, size_); }
    // Binds the multisampled framebuffer again (after a resolve), to draw on.
    void resume();
    // The colour of one pixel as it will be shown: resolved into the destination and read there.
    glm::vec3 read_pixel(glm::ivec2 gl_pixel);

    int samples() const { return multisampled_ ? samples_ : 1; }  // this frame's

private:
    void release();

    GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
    GLuint destination_ = 0;
    glm::ivec2 size_{0};            // this frame's
    glm::ivec2 allocated_size_{0};  // framebuffer_'s
    int samples_ = 0;
    bool multisampled_ = false;  // this frame draws into framebuffer_
};

}  // namespace shadelab
