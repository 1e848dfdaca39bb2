// An OpenGL 3.3 core context without a display, through OSMesa (Mesa's llvmpipe), rendering
// into a buffer in memory. The GL functions are loaded from it with glad.
#pragma once
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

class HeadlessContext {
public:
    // Creates and makes current a context with a size x size buffer; nullptr and a message on failure.
    static std::unique_ptr<HeadlessContext> create(glm::ivec2 size, std::string& error);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    bool resize(glm::ivec2 size);  // keeps the context (and its shaders, meshes); new buffer
    glm::ivec2 size() const { return size_; }

private:
    HeadlessContext() = default;
    void* context_ = nullptr;  // OSMesaContext
    std::vector<unsigned char> buffer_;
    glm::ivec2 size_{0};
};

}  // namespace shadelab
