// `shadelab render`: one state to one PNG, headless, with an optional pick and JSON report.
#pragma once
#include "core/lab_state.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

struct RenderOptions {
    LabState state;
    glm::ivec2 size{800, 600};
    bool plain = false;
    bool ui = false;                // also draw the panel, as in the window
    std::optional<glm::ivec2> pick;
    std::filesystem::path report;   // empty: none
    std::filesystem::path out;
    std::filesystem::path shaders;  // empty: find_shader_directory()
};

constexpr int kMaxImageSide = 8192;

// Parses the arguments after "render"; every problem is one line in errors.
// The state starts from base, then --state files, then --set.
RenderOptions parse_render_options(const std::vector<std::string>& args, std::vector<std::string>& errors,
                                   const LabState& base = LabState{});

// Parses "WxH" (each side 1..kMaxImageSide).
std::optional<glm::ivec2> parse_size(const std::string& text);

// Renders and writes the files; returns the exit status, messages on stderr.
int render_to_files(const RenderOptions& options);

int run_render_command(const std::vector<std::string>& args);

}  // namespace shadelab
