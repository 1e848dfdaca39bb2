// The shadelab command line: dispatches to the subcommands, or opens the lab.
#include "cli/exit_codes.h"
#include "cli/params_command.h"
#include "cli/render_command.h"
#include "shadelab/version.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage = R"(ShadeLab - an interactive lab for local lighting and shading models

Usage:
  shadelab                          open the lab in a window (headless: render the default state)
  shadelab render [--set KEY=VALUE]... [--state FILE] [--size WxH] [--plain]
                  [--pick X,Y] [--report FILE.json] [--shaders DIR] --out FILE.png
  shadelab params                   list every state parameter, its values and meaning
  shadelab --help | --version

render:
  --set KEY=VALUE   set one parameter (repeatable; applied after --state)
  --state FILE      a file of KEY=VALUE lines ('#' starts a comment)
  --size WxH        image size, default 800x600, at most 8192 on a side
  --plain           only the lit surface over the background, no overlays
  --pick X,Y        pick the pixel at column X, row Y (origin top-left)
  --report FILE     write the readout at the pick as JSON (needs --pick)
  --shaders DIR     load the GLSL files from DIR (also: SHADELAB_SHADERS)
  --out FILE.png    where to write the image

Exit status: 0 success, 1 failure (no OpenGL context, shader error), 2 bad input.
)";

int open_lab() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display && *display) || (wayland && *wayland)) {
        std::cerr << "shadelab: the interactive window is not built yet; rendering headless instead\n";
    } else {
        std::cout << "shadelab: no display found (DISPLAY is not set): rendering the default state headless\n";
    }
    const char* cache = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    const std::filesystem::path folder = cache && *cache ? std::filesystem::path(cache) / "shadelab"
                                         : home && *home ? std::filesystem::path(home) / ".cache" / "shadelab"
                                                         : std::filesystem::temp_directory_path() / "shadelab";
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    shadelab::RenderOptions options;
    options.out = folder / "default-state.png";
    const int status = shadelab::render_to_files(options);
    if (status == shadelab::kExitOk) std::cout << options.out.string() << "\n";
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) return open_lab();
    const std::string& command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kUsage;
        return shadelab::kExitOk;
    }
    if (command == "--version") {
        std::cout << "shadelab " << SHADELAB_VERSION << "\n";
        return shadelab::kExitOk;
    }
    if (command == "render") return shadelab::run_render_command(rest);
    if (command == "params") return shadelab::run_params_command();
    std::cerr << "shadelab: unknown command '" << command << "' (accepted: render, params, --help, --version)\n";
    return shadelab::kExitBadInput;
}
