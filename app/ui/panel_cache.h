// The panel rarely changes between frames, yet llvmpipe rasterised its text and translucent
// backgrounds every frame, at about the cost of the lit surface (README, Performance). PanelCache
// draws ImGui's draw data as the OpenGL3 backend does, except that the panel's draw lists (its
// window and the child windows in it) are copied from the pixels they gave last time when those
// lists and what lies under them are the same as then: the same pixels, without drawing them.
//
// What lies under the panel is the frame's clear colour (the 3D view must end left of it) and
// whatever ImGui drew before it; the copy is used only when no earlier draw list reaches it.
#pragma once
#include "render/gl.h"

#include <cstddef>
#include <glm/glm.hpp>
#include <imgui.h>
#include <vector>

namespace shadelab {

// What the frame drew under the panel before ImGui: LabView::panel_backdrop().
struct PanelBackdrop {
    const char* window = nullptr;  // the panel's ImGui window
    glm::vec3 background{0.0f};    // the colour the whole framebuffer was cleared to
    int view_end = 0;              // the first pixel column right of the 3D view
};

class PanelCache {
public:
    PanelCache() = default;
    ~PanelCache();  // needs the GL context current
    PanelCache(const PanelCache&) = delete;
    PanelCache& operator=(const PanelCache&) = delete;

    // Draws data into the bound framebuffer; without a backdrop, all of it as the backend does.
    void render(ImDrawData& data, const PanelBackdrop* backdrop);

private:
    // Copies the rectangle at origin (GL window coordinates) of destination into the cache.
    void store(GLuint destination, glm::ivec2 origin, glm::ivec2 size);
    void release();

    std::vector<std::byte> key_, next_key_;  // what the cached pixels were drawn from
    GLuint framebuffer_ = 0, color_ = 0;
    glm::ivec2 allocated_{0};
};

}  // namespace shadelab
