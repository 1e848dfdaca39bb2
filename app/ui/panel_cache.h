// The panels rarely change between frames, yet llvmpipe rasterised their text and translucent
// backgrounds every frame, at about the cost of the lit surface (README, Performance). PanelCache
// draws ImGui's draw data as the OpenGL3 backend does, except that each panel's draw lists (the
// controls at the right, the side pane at the left: a window and the child windows in it) are
// copied from the pixels they gave last time when those lists and what lies under them are the
// same as then: the same pixels, without drawing them.
//
// What lies under a panel is the frame's clear colour (the 3D view must lie beside it) and
// whatever ImGui drew before it; the copy is used only when no earlier draw list reaches it.
#pragma once
#include "render/gl.h"

#include <cstddef>
#include <glm/glm.hpp>
#include <imgui.h>
#include <vector>

namespace shadelab {

// What the frame drew under the panels before ImGui: LabView::panel_backdrop().
struct PanelBackdrop {
    glm::vec3 background{0.0f};   // the colour the whole framebuffer was cleared to
    int view_begin = 0;           // the 3D view's first pixel column
    int view_end = 0;             // the first pixel column right of the 3D view
    const char* panel = nullptr;  // the ImGui window right of the view (nullptr: none this frame)
    const char* pane = nullptr;   // the one left of it (nullptr: none)
};

class PanelCache {
public:
    PanelCache() = default;
    PanelCache(const PanelCache&) = delete;
    PanelCache& operator=(const PanelCache&) = delete;

    // Draws data into the bound framebuffer; without a backdrop, all of it as the backend does.
    void render(ImDrawData& data, const PanelBackdrop* backdrop);

private:
    struct Copy {               // one panel's last pixels
        ~Copy() { release(); }  // needs the GL context current
        // Copies the rectangle at origin (GL window coordinates) of destination into the copy.
        void store(GLuint destination, glm::ivec2 origin, glm::ivec2 size);
        void release();
        std::vector<std::byte> key, next_key;  // what the pixels were drawn from
        GLuint framebuffer = 0, color = 0;
        glm::ivec2 allocated{0};
    };
    // Draws lists [first, last), one panel's, from its copy when that is exact, else draws and stores them.
    // [from, to) are the pixel columns the panel may touch.
    static void draw_panel(ImDrawData& data, int first, int last, int from, int to, const PanelBackdrop& backdrop,
                           Copy& copy);

    Copy copies_[2];  // the panel's, the side pane's
};

}  // namespace shadelab
