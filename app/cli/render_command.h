// `shadelab render`: one state to one PNG, headless, with an optional pick and JSON report.
#pragma once
#include "cli/command_line.h"
#include "cli/lab_options.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace shadelab {

struct RenderOptions {
    LabSetup lab;
    glm::ivec2 size{800, 600};
    bool plain = false;
    bool ui = false;  // also draw the panel, as in the window
    std::optional<glm::ivec2> pick;
    std::filesystem::path report;  // empty: none
    std::filesystem::path out;
};

// Adds `render` to the shadelab app.
Subcommand add_render_command(CLI::App& shadelab);

// The arguments after "render", read as the subcommand reads them; every problem is one line in errors.
RenderOptions parse_render_options(const std::vector<std::string>& args, std::vector<std::string>& errors);

// Renders and writes the files; returns the exit status, messages on stderr.
int render_to_files(const RenderOptions& options);

}  // namespace shadelab
