#include "platform/headless_context.h"

#include "render/gl.h"

#include <GL/osmesa.h>

namespace shadelab {

std::unique_ptr<HeadlessContext> HeadlessContext::create(glm::ivec2 size, std::string& error) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    std::unique_ptr<HeadlessContext> context(new HeadlessContext);
    context->context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context->context_) {
        error = "cannot create an OpenGL 3.3 core context with OSMesa (is libosmesa6 installed?)";
        return nullptr;
    }
    if (!context->resize(size)) {
        error = "cannot make the OSMesa context current at " + std::to_string(size.x) + "x" + std::to_string(size.y);
        return nullptr;
    }
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress))) {
        error = "cannot load OpenGL 3.3 core functions from the OSMesa context";
        return nullptr;
    }
    return context;
}

bool HeadlessContext::resize(glm::ivec2 size) {
    buffer_.assign(std::size_t(size.x) * std::size_t(size.y) * 4, 0);
    size_ = size;
    return OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, size.x, size.y);
}

HeadlessContext::~HeadlessContext() {
    if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace shadelab
