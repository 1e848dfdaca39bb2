#include "ui/animation_export.h"

#include "core/export_paths.h"
#include "core/gif_file.h"
#include "core/atomic_file.h"
#include "ui/picture_renderer.h"

#include <algorithm>
#include <stdexcept>

namespace shadelab {

std::optional<Animation> chosen_animation(const RecordSettings& settings, std::string& error) {
    switch (settings.kind) {
        case AnimationKind::Orbit: return Animation{};
        case AnimationKind::Sweep: return parse_sweep(settings.sweep, settings.logarithmic, error);
        case AnimationKind::Toggle: return parse_toggle(settings.toggle, error);
    }
    return std::nullopt;
}

ExportResult export_animation(const LabState& state, const LabView& view, glm::ivec2 window_framebuffer,
                              const std::filesystem::path& shader_directory, std::time_t now) {
    const RecordSettings& settings = view.ui.recording;
    const glm::ivec2 size = export_size(view.ui.exporting, window_framebuffer);
    std::string error;
    const auto animation = chosen_animation(settings, error);
    if (!animation) return {false, {}, "Not recorded: " + error};
    if (size.x > kMaxAnimationSize.x || size.y > kMaxAnimationSize.y)
        return {false,
                {},
                "Not recorded: " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                    " is too large to record (at most " + std::to_string(kMaxAnimationSize.x) + "x" +
                    std::to_string(kMaxAnimationSize.y) + "): choose a smaller size"};
    const int frames = std::clamp(settings.frames, kMinAnimationFrames, kMaxAnimationFrames);
    if (const auto problems = invalid_frames(state, *animation, frames); !problems.empty())
        return {false, {}, "Not recorded: " + problems.front()};
    UiState ui = view.ui;
    ui.show_panel = ui.exporting.with_panels;
    GifEncoder gif(size, gif_delay_centiseconds(double(settings.fps)));
    try {
        PictureRenderer renderer(size, export_ui_scale(view.info().view_scale, window_framebuffer, size), ui.theme,
                                 shader_directory);
        for (int i = 0; i < frames; ++i)
            if (const auto failed = gif.add_frame(
                    renderer.render(animation_frame(state, *animation, i, frames), ui, view.side_pane)))
                return {false, {}, "Not recorded: " + *failed};
    } catch (const std::runtime_error& e) {  // a ShaderError too
        return {false, {}, std::string("Not recorded: ") + e.what()};
    }
    const auto bytes = gif.finish(error);
    if (!bytes) return {false, {}, "Not recorded: " + error};
    const std::filesystem::path file = unused_export_name(ui.exporting.folder, now, ".gif");
    if (const auto failed = write_file_atomically(file, *bytes)) return {false, {}, "Not recorded: " + *failed};
    return {true, file,
            "Recorded " + file.string() + " (" + std::to_string(frames) + " frames, " + std::to_string(size.x) + "x" +
                std::to_string(size.y) + ")"};
}

}  // namespace shadelab
