// The bare headless floor: an OSMesa OpenGL 3.3 core context, FloorScene drawn, read back and
// written as a PNG with ShadeLab's own encoder (core/png_io.h: the encoding is not what the floor
// compares), one thread, nothing overlapped. Once (the default) it is what a cold `shadelab render`
// must do at least; with --frames N, N pictures in one process, what `shadelab shots` must do at
// least for N shots (each written over the last: the file's name is not what it measures).
#include "core/png_io.h"
#include "floor_scene.h"

#include <GL/osmesa.h>
#include <algorithm>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
    floor_bench::FloorOptions options;
    options.size = {800, 600};  // render's and shots' default size
    options.frames = 1;
    if (!floor_bench::parse_floor_options(argc, argv, options)) return 2;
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
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    const std::size_t row = std::size_t(options.size.x) * 4;
    std::vector<unsigned char> buffer(row * std::size_t(options.size.y));
    if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, options.size.x, options.size.y) ||
        !gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)))
        return 1;
    std::vector<unsigned char> pixels(buffer.size());
    bool written = true;
    {
        floor_bench::FloorScene scene(options);
        floor_bench::print_renderer();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        for (int frame = 0; frame < options.frames && written; ++frame) {
            scene.draw();
            glReadPixels(0, 0, options.size.x, options.size.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
            shadelab::Image top_down(options.size.x, options.size.y);  // GL rows run bottom-up
            for (int y = 0; y < options.size.y; ++y)
                std::copy_n(&pixels[std::size_t(options.size.y - 1 - y) * row], row, top_down.at(0, y));
            written = !shadelab::write_png(options.out, top_down);
        }
    }
    OSMesaDestroyContext(context);
    return written ? 0 : 1;
}
