// ShadeLab benchmarks (Google Benchmark). Everything is software-rendered: OSMesa, Mesa llvmpipe.
//
//   frame/SHADING/WxH/tess:N/draw       one warm headless frame of the default state (only the
//                                       shading, size and sphere tessellation changed):
//                                       Renderer::draw_lit_frame, then glFinish.
//   frame/SHADING/WxH/tess:N/draw+read  the same, then Renderer::read_pixels instead of glFinish:
//                                       the whole frame-to-image cost.
//       The Phong series at 800x600 over tessellation 16..512 and at tessellation 64 over
//       640x480..3840x2160 is the scale report (README, Performance).
//   frame/SHADING/WxH/tess:N/lights:L/draw  the draw with L lights shining (lights 2.. at their
//                                       defaults): how the frame time grows with the lights, per
//                                       pixel (Phong shading) and per vertex (Gouraud).
//       One OSMesa context serves every size (HeadlessContext::resize keeps it, with its shaders
//       and mesh); each mesh is uploaded once, outside the timed loop, and one untimed frame
//       first warms llvmpipe's shader JIT. Median of 5 repetitions, wall-clock time (the CPU
//       column counts only the calling thread; llvmpipe rasterises on threads of its own).
//   png/level:L/filters:F               encode_png of one 800x600 frame of the default state (what
//                                       a lesson shot is) at zlib level L with row filters F; the
//                                       bytes counter is the file's size. This measurement chose
//                                       PngEncoding's default (core/png_io.h).
//   cold_render                         one whole `shadelab render --out X.png` process, spawned
//                                       (posix_spawn, no shell) and waited for; its exit status
//                                       must be 0. Median of 10 runs.
//   cold_render/plain                   the same with --plain (the lit surface only, no lab frame).
//
// Run: ./lab bench   (Release; Google Benchmark's flags pass through, e.g. --benchmark_filter=cold)
// It reports times and asserts none.
#include "core/lab_state.h"
#include "core/mesh.h"
#include "core/png_io.h"
#include "platform/headless_context.h"
#include "render/gl.h"
#include "render/renderer.h"
#include "render/shader_program.h"  // ShaderError

#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <spawn.h>
#include <string>
#include <utility>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace {

using namespace shadelab;

// The one context and renderer the frame benchmarks share, made on first use. The renderer is
// declared after the context, so it is destroyed first, while its context still exists.
struct Lab {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    int tessellation = -1;  // of the uploaded sphere
};

Lab* shared_lab(std::string& error) {
    static Lab lab;
    static std::string setup_error;
    if (!lab.renderer && setup_error.empty()) {
        lab.context = HeadlessContext::create({800, 600}, setup_error);
        if (lab.context) {
            try {
                // The shaders the built shadelab uses (copied beside it), as cold_render does.
                const auto shaders = std::filesystem::path(SHADELAB_EXE).parent_path() / "shaders";
                lab.renderer = std::make_unique<Renderer>(shaders);
            } catch (const ShaderError& e) {
                setup_error = e.what();
            }
        }
    }
    error = setup_error;
    return lab.renderer ? &lab : nullptr;
}

enum class Frame { Draw, DrawAndRead };

void frame(benchmark::State& st, glm::ivec2 size, int tessellation, Shading shading, int lights, Frame what) {
    std::string error;
    Lab* lab = shared_lab(error);
    if (!lab) return st.SkipWithError(error.c_str());
    if (lab->context->size() != size && !lab->context->resize(size))
        return st.SkipWithError("cannot resize the OSMesa buffer");
    if (lab->tessellation != tessellation) {
        lab->renderer->set_mesh(make_sphere(tessellation));
        lab->tessellation = tessellation;
    }
    LabState state;
    state.shading = shading;
    state.tessellation = tessellation;
    state.light_count = lights;

    // Untimed warm-up frame, which also checks that the sphere is there (centre != corner).
    lab->renderer->draw_lit_frame(state, size, state.camera, state.background);
    const Image first = Renderer::read_pixels(size);
    if (glGetError() != GL_NO_ERROR) return st.SkipWithError("OpenGL error in the warm-up frame");
    if (std::memcmp(first.at(size.x / 2, size.y / 2), first.at(0, 0), 4) == 0)
        return st.SkipWithError("the warm-up frame shows no sphere at the centre");

    for (auto _ : st) {
        lab->renderer->draw_lit_frame(state, size, state.camera, state.background);
        if (what == Frame::Draw) glFinish();
        else benchmark::DoNotOptimize(Renderer::read_pixels(size));
    }
}

void png(benchmark::State& st, PngEncoding encoding) {
    std::string error;
    Lab* lab = shared_lab(error);
    if (!lab) return st.SkipWithError(error.c_str());
    const glm::ivec2 size{800, 600};
    if (lab->context->size() != size && !lab->context->resize(size))
        return st.SkipWithError("cannot resize the OSMesa buffer");
    LabState state;
    if (lab->tessellation != state.tessellation) {
        lab->renderer->set_mesh(make_sphere(state.tessellation));
        lab->tessellation = state.tessellation;
    }
    lab->renderer->draw_lit_frame(state, size, state.camera, state.background);
    const Image image = Renderer::read_pixels(size);
    std::size_t bytes = 0;
    for (auto _ : st) {
        const std::string file = encode_png(image, encoding);
        if (file.empty()) return st.SkipWithError("encode_png failed");
        bytes = file.size();
    }
    st.counters["bytes"] = double(bytes);
}

const char* name(PngFilters f) {
    switch (f) {
        case PngFilters::None: return "none";
        case PngFilters::Sub: return "sub";
        case PngFilters::Up: return "up";
        case PngFilters::Paeth: return "paeth";
        case PngFilters::Fast: return "fast";
        case PngFilters::All: return "all";
    }
    return "?";
}

void cold_render(benchmark::State& st, std::vector<std::string> options) {
    namespace fs = std::filesystem;
    const fs::path out = fs::temp_directory_path() / ("shadelab-bench-" + std::to_string(getpid()) + ".png");
    std::vector<std::string> args = {SHADELAB_EXE, "render", "--out", out.string()};
    args.insert(args.end(), options.begin(), options.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    for (auto _ : st) {
        pid_t pid = 0;
        if (posix_spawn(&pid, SHADELAB_EXE, nullptr, nullptr, argv.data(), environ) != 0) {
            st.SkipWithError("cannot start " SHADELAB_EXE);
            break;
        }
        int status = 0;
        if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            st.SkipWithError("shadelab render did not exit with status 0");
            break;
        }
    }
    std::error_code ignored;
    fs::remove(out, ignored);
}

const char* name(Shading s) {
    switch (s) {
        case Shading::Flat: return "flat";
        case Shading::Gouraud: return "gouraud";
        case Shading::Phong: return "phong";
    }
    return "?";
}

void add(const std::string& label, Shading shading, glm::ivec2 size, int tessellation, int lights, Frame what) {
    benchmark::RegisterBenchmark(label.c_str(), frame, size, tessellation, shading, lights, what)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

std::string frame_label(Shading shading, glm::ivec2 size, int tessellation) {
    return std::string("frame/") + name(shading) + "/" + std::to_string(size.x) + "x" + std::to_string(size.y) +
           "/tess:" + std::to_string(tessellation);
}

void add_frame(Shading shading, glm::ivec2 size, int tessellation) {
    for (Frame what : {Frame::Draw, Frame::DrawAndRead})
        add(frame_label(shading, size, tessellation) + (what == Frame::Draw ? "/draw" : "/draw+read"), shading, size,
            tessellation, 1, what);
}

void add_light_series(Shading shading, glm::ivec2 size, int tessellation) {
    for (int lights = 1; lights <= kMaxLights; ++lights)
        add(frame_label(shading, size, tessellation) + "/lights:" + std::to_string(lights) + "/draw", shading, size,
            tessellation, lights, Frame::Draw);
}

}  // namespace

int main(int argc, char** argv) {
    // In this order, so that each tessellation is uploaded once.
    for (int tessellation : {16, 32, 64, 128, 256, 512}) {  // the scale report: triangles
        add_frame(Shading::Phong, {800, 600}, tessellation);
        if (tessellation == 32 || tessellation == 256) add_frame(Shading::Phong, {1920, 1080}, tessellation);
        if (tessellation == 32) add_light_series(Shading::Phong, {1920, 1080}, 32);  // bound by its pixels
        if (tessellation == 64)                                                      // the scale report: pixels
            for (glm::ivec2 size : {glm::ivec2(640, 480), glm::ivec2(1280, 720), glm::ivec2(3840, 2160)})
                add_frame(Shading::Phong, size, 64);
    }
    add_frame(Shading::Flat, {1920, 1080}, 256);
    add_frame(Shading::Gouraud, {1920, 1080}, 256);
    add_light_series(Shading::Gouraud, {1920, 1080}, 256);  // bound by its vertices
    for (int level : {1, 3, 6, 9})
        for (PngFilters filters : {PngFilters::None, PngFilters::Sub, PngFilters::Up, PngFilters::Paeth,
                                   PngFilters::Fast, PngFilters::All}) {
            const std::string label = "png/level:" + std::to_string(level) + "/filters:" + name(filters);
            benchmark::RegisterBenchmark(label.c_str(), png, PngEncoding{level, filters})
                ->Repetitions(5)
                ->ReportAggregatesOnly(true)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
        }
    const std::pair<const char*, std::vector<std::string>> cold_variants[] = {{"cold_render", {}},
                                                                              {"cold_render/plain", {"--plain"}}};
    for (const auto& [label, options] : cold_variants) {
        benchmark::RegisterBenchmark(label, cold_render, options)
            ->Iterations(1)
            ->Repetitions(10)
            ->ReportAggregatesOnly(true)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }

    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
