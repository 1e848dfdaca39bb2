// One headless GL context and renderer shared by the render tests of this binary.
#pragma once
#include "platform/headless_context.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

namespace shadelab::test {

struct HeadlessGl {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
};

// Creates the context on first use at the given size and resizes it afterwards.
inline HeadlessGl& headless_gl(glm::ivec2 size) {
    static HeadlessGl gl = [&] {
        std::string error;
        HeadlessGl made;
        made.context = HeadlessContext::create(size, error);
        if (!made.context) ADD_FAILURE() << error;
        else made.renderer = std::make_unique<Renderer>(find_shader_directory());
        return made;
    }();
    if (gl.context) gl.context->resize(size);  // also makes it current again after another test's context
    return gl;
}

}  // namespace shadelab::test
