#include "ui/panel_cache.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>

namespace shadelab {

namespace {

// Draws the lists [first, last) of data, as one ImDrawData of them.
void draw_lists(const ImDrawData& data, int first, int last) {
    if (first >= last) return;
    ImDrawData part = data;
    part.CmdLists = data.CmdLists + first;
    part.CmdListsCount = last - first;
    part.TotalVtxCount = part.TotalIdxCount = 0;
    for (int i = first; i < last; ++i) {
        part.TotalVtxCount += data.CmdLists[i]->VtxBuffer.Size;
        part.TotalIdxCount += data.CmdLists[i]->IdxBuffer.Size;
    }
    ImGui_ImplOpenGL3_RenderDrawData(&part);
}

template <class T>
void append(std::vector<std::byte>& key, const T* values, std::size_t count) {
    const std::size_t at = key.size(), size = count * sizeof(T);
    key.resize(at + size);
    if (size > 0) std::memcpy(key.data() + at, values, size);
}

template <class T>
void append(std::vector<std::byte>& key, const ImVector<T>& values) {
    append(key, &values.Size, 1);
    append(key, values.Data, std::size_t(values.Size));
}

struct Pixels {  // GL window coordinates: x0, y0 included, x1, y1 excluded
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x0 >= x1 || y0 >= y1; }
    bool meets(const Pixels& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    void add(const Pixels& o) {
        if (o.empty()) return;
        *this = empty() ? o : Pixels{std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
    }
};

// The pixels the backend lets a command touch: its scissor rectangle, computed as
// ImGui_ImplOpenGL3_RenderDrawData computes it (nothing when it skips the command).
Pixels scissor(const ImDrawData& data, const ImDrawCmd& cmd, int framebuffer_height) {
    const ImVec2 off = data.DisplayPos, scale = data.FramebufferScale;
    const ImVec2 min((cmd.ClipRect.x - off.x) * scale.x, (cmd.ClipRect.y - off.y) * scale.y);
    const ImVec2 max((cmd.ClipRect.z - off.x) * scale.x, (cmd.ClipRect.w - off.y) * scale.y);
    if (max.x <= min.x || max.y <= min.y) return {};
    const int x = int(min.x), y = int(float(framebuffer_height) - max.y);
    return {x, y, x + int(max.x - min.x), y + int(max.y - min.y)};
}

// A rectangle around every vertex of a list, a pixel wider on each side: no pixel it draws is outside.
Pixels vertex_bounds(const ImDrawData& data, const ImDrawList& list, int framebuffer_height) {
    if (list.VtxBuffer.Size == 0) return {};
    ImVec2 low(INFINITY, INFINITY), high(-INFINITY, -INFINITY);
    for (const ImDrawVert& v : list.VtxBuffer) {
        low = ImMin(low, v.pos);
        high = ImMax(high, v.pos);
    }
    const ImVec2 off = data.DisplayPos, scale = data.FramebufferScale;
    const float h = float(framebuffer_height);
    return {int(std::floor((low.x - off.x) * scale.x)) - 1, int(std::floor(h - (high.y - off.y) * scale.y)) - 1,
            int(std::ceil((high.x - off.x) * scale.x)) + 1, int(std::ceil(h - (low.y - off.y) * scale.y)) + 1};
}

// Blits box of one framebuffer to another at `to`, leaving the bindings and the scissor test as they were.
void copy_pixels(GLuint from, glm::ivec2 from_origin, GLuint to, glm::ivec2 to_origin, glm::ivec2 size) {
    GLint read = 0, draw = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    const GLboolean scissor_test = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);  // it would clip the blit
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    const glm::ivec2 from_end = from_origin + size, to_end = to_origin + size;
    glBlitFramebuffer(from_origin.x, from_origin.y, from_end.x, from_end.y, to_origin.x, to_origin.y, to_end.x,
                      to_end.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
    if (scissor_test) glEnable(GL_SCISSOR_TEST);
}

}  // namespace

PanelCache::~PanelCache() { release(); }

void PanelCache::release() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &color_);
    framebuffer_ = color_ = 0;
    allocated_ = glm::ivec2(0);
    key_.clear();
}

void PanelCache::render(ImDrawData& data, const PanelBackdrop* backdrop) {
    const int count = data.CmdListsCount;
    ImGuiWindow* const panel = backdrop ? ImGui::FindWindowByName(backdrop->window) : nullptr;
    if (!panel) return draw_lists(data, 0, count);
    // The panel's lists: its window's and its child windows', one run in the draw order.
    std::vector<const ImDrawList*> own;
    for (const ImGuiWindow* window : ImGui::GetCurrentContext()->Windows)
        if (window->RootWindow == panel) own.push_back(window->DrawList);
    const auto is_own = [&](int i) { return std::find(own.begin(), own.end(), data.CmdLists[i]) != own.end(); };
    int first = 0;
    while (first < count && !is_own(first)) ++first;
    int last = first;
    while (last < count && is_own(last)) ++last;
    for (int i = last; i < count; ++i)
        if (is_own(i)) return draw_lists(data, 0, count);

    GLint destination = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &destination);
    const glm::ivec2 framebuffer(int(data.DisplaySize.x * data.FramebufferScale.x),
                                 int(data.DisplaySize.y * data.FramebufferScale.y));
    next_key_.clear();
    append(next_key_, &destination, 1);
    append(next_key_, &framebuffer, 1);
    append(next_key_, &backdrop->background, 1);
    append(next_key_, &data.DisplayPos, 1);
    append(next_key_, &data.FramebufferScale, 1);
    // The panel never draws over the 3D view (its border's antialiased fringe reached a column in).
    const float view_end = data.DisplayPos.x + float(backdrop->view_end) / data.FramebufferScale.x;
    Pixels box;
    for (int i = first; i < last; ++i) {
        ImDrawList& list = *data.CmdLists[i];
        for (ImDrawCmd& cmd : list.CmdBuffer) {
            cmd.ClipRect.x = std::max(cmd.ClipRect.x, view_end);
            if (cmd.UserCallback) return draw_lists(data, 0, count);  // it may draw anything
            box.add(scissor(data, cmd, framebuffer.y));
        }
        append(next_key_, list.VtxBuffer);
        append(next_key_, list.IdxBuffer);
        append(next_key_, list.CmdBuffer);
    }
    box = {std::max(box.x0, 0), std::max(box.y0, 0), std::min(box.x1, framebuffer.x), std::min(box.y1, framebuffer.y)};
    append(next_key_, &box, 1);
    // Under the box lies only the clear colour: the 3D view ends left of it, no earlier list reaches it.
    bool alone = !box.empty() && box.x0 >= backdrop->view_end;
    for (int i = 0; i < first && alone; ++i) alone = !vertex_bounds(data, *data.CmdLists[i], framebuffer.y).meets(box);
    if (!alone) return draw_lists(data, 0, count);

    draw_lists(data, 0, first);
    const glm::ivec2 origin(box.x0, box.y0), size(box.x1 - box.x0, box.y1 - box.y0);
    if (framebuffer_ && next_key_ == key_) {
        copy_pixels(framebuffer_, glm::ivec2(0), GLuint(destination), origin, size);
    } else {
        draw_lists(data, first, last);
        store(GLuint(destination), origin, size);
    }
    draw_lists(data, last, count);
}

void PanelCache::store(GLuint destination, glm::ivec2 origin, glm::ivec2 size) {
    if (!framebuffer_ || size != allocated_) {
        release();
        glGenRenderbuffers(1, &color_);
        glBindRenderbuffer(GL_RENDERBUFFER, color_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        GLint draw = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
        glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
        const bool complete = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
        if (!complete) return release();  // the panel is drawn every frame then
        allocated_ = size;
    }
    copy_pixels(destination, origin, framebuffer_, glm::ivec2(0), size);
    std::swap(key_, next_key_);  // both keep their capacity: no allocation per frame
}

}  // namespace shadelab
