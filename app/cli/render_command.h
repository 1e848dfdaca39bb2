// `shadelab render`: one state to one PNG, headless, with an optional pick and JSON report.
#pragma once
#include "core/lab_state.h"
#include "lessons/lesson.h"
#include "ui/theme.h"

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
    std::optional<Lesson> lesson;   // --lesson FILE: its step's state, and its pane with --ui or in the window
    std::optional<std::size_t> step;        // --step N, from 0; nullopt when not given
    std::vector<std::string> assignments;   // the --set values, re-applied over a lesson's step when it opens
    Look look;                      // --ui-scale, --high-contrast, --present
    bool present = false;           // --present: the presenter look, fullscreen in the window
    bool teacher_notes = false;     // --teacher-notes: the lesson pane shows each step's notes
};

constexpr int kMaxImageSide = 8192;
constexpr float kMinUiScale = 0.5f, kMaxUiScale = 4.0f;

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
