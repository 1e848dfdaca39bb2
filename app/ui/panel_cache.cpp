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

// Blits the rectangle at from_origin of `from` to to_origin of `to`, leaving the bindings and the
// scissor test as they were.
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

void PanelCache::Copy::release() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &color);
    framebuffer = color = 0;
    allocated = glm::ivec2(0);
    key.clear();
}

void PanelCache::render(ImDrawData& data, const PanelBackdrop* backdrop) {
    const int count = data.CmdListsCount;
    struct Run {
        int first, last, from, to;  // its lists; the pixel columns it may touch
        Copy* copy;
    };
    std::vector<Run> runs;
    const auto find_run = [&](const char* name, int from, int to, Copy& copy) {
        ImGuiWindow* const root = name ? ImGui::FindWindowByName(name) : nullptr;
        if (!root) return;
        // Its window's and its child windows' lists, one run in the draw order.
        std::vector<const ImDrawList*> own;
        for (const ImGuiWindow* window : ImGui::GetCurrentContext()->Windows)
            if (window->RootWindow == root) own.push_back(window->DrawList);
        const auto is_own = [&](int i) { return std::find(own.begin(), own.end(), data.CmdLists[i]) != own.end(); };
        int first = 0;
        while (first < count && !is_own(first)) ++first;
        int last = first;
        while (last < count && is_own(last)) ++last;
        for (int i = last; i < count; ++i)
            if (is_own(i)) return;
        if (first < last) runs.push_back({first, last, from, to, &copy});
    };
    if (backdrop) {
        const int width = int(data.DisplaySize.x * data.FramebufferScale.x);
        find_run(backdrop->panel, backdrop->view_end, width, copies_[0]);
        find_run(backdrop->pane, 0, backdrop->view_begin, copies_[1]);
    }
    std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.first < b.first; });
    int at = 0;
    for (const Run& run : runs) {
        draw_lists(data, at, run.first);
        draw_panel(data, run.first, run.last, run.from, run.to, *backdrop, *run.copy);
        at = run.last;
    }
    draw_lists(data, at, count);
}

void PanelCache::draw_panel(ImDrawData& data, int first, int last, int from, int to, const PanelBackdrop& backdrop,
                            Copy& copy) {
    GLint destination = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &destination);
    const glm::ivec2 framebuffer(int(data.DisplaySize.x * data.FramebufferScale.x),
                                 int(data.DisplaySize.y * data.FramebufferScale.y));
    std::vector<std::byte>& key = copy.next_key;
    key.clear();
    append(key, &destination, 1);
    append(key, &framebuffer, 1);
    append(key, &backdrop.background, 1);
    append(key, &data.DisplayPos, 1);
    append(key, &data.FramebufferScale, 1);
    // A panel never draws over the 3D view (a border's antialiased fringe reached a column into it).
    const float left = data.DisplayPos.x + float(from) / data.FramebufferScale.x,
                right = data.DisplayPos.x + float(to) / data.FramebufferScale.x;
    Pixels box;
    bool callback = false;
    for (int i = first; i < last; ++i) {
        ImDrawList& list = *data.CmdLists[i];
        for (ImDrawCmd& cmd : list.CmdBuffer) {
            cmd.ClipRect.x = std::max(cmd.ClipRect.x, left);
            cmd.ClipRect.z = std::min(cmd.ClipRect.z, right);
            callback = callback || cmd.UserCallback;  // it may draw anything
            box.add(scissor(data, cmd, framebuffer.y));
        }
        append(key, list.VtxBuffer);
        append(key, list.IdxBuffer);
        append(key, list.CmdBuffer);
    }
    box = {std::max(box.x0, 0), std::max(box.y0, 0), std::min(box.x1, framebuffer.x), std::min(box.y1, framebuffer.y)};
    append(key, &box, 1);
    // Under the box lies only the clear colour: the 3D view is beside it, no earlier list reaches it.
    bool alone = !callback && !box.empty() && box.x0 >= from && box.x1 <= to &&
                 (box.x0 >= backdrop.view_end || box.x1 <= backdrop.view_begin);
    for (int i = 0; i < first && alone; ++i) alone = !vertex_bounds(data, *data.CmdLists[i], framebuffer.y).meets(box);
    const glm::ivec2 origin(box.x0, box.y0), size(box.x1 - box.x0, box.y1 - box.y0);
    if (!alone) {
        draw_lists(data, first, last);
    } else if (copy.framebuffer && copy.next_key == copy.key) {
        copy_pixels(copy.framebuffer, glm::ivec2(0), GLuint(destination), origin, size);
    } else {
        draw_lists(data, first, last);
        copy.store(GLuint(destination), origin, size);
    }
}

void PanelCache::Copy::store(GLuint destination, glm::ivec2 origin, glm::ivec2 size) {
    if (!framebuffer || size != allocated) {
        release();
        glGenRenderbuffers(1, &color);
        glBindRenderbuffer(GL_RENDERBUFFER, color);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        GLint draw = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
        glGenFramebuffers(1, &framebuffer);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
        glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        const bool complete = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
        if (!complete) return release();  // the panel is drawn every frame then
        allocated = size;
    }
    copy_pixels(destination, origin, framebuffer, glm::ivec2(0), size);
    std::swap(key, next_key);  // both keep their capacity: no allocation per frame
}

}  // namespace shadelab
