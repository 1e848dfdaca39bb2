#include "ui/picture_export.h"

#include "core/export_paths.h"
#include "core/png_io.h"
#include "ui/picture_renderer.h"

#include <algorithm>
#include <stdexcept>

namespace shadelab {

glm::ivec2 export_size(const ExportSettings& settings, glm::ivec2 window_framebuffer) {
    switch (settings.resolution) {
        case ExportResolution::Window: return window_framebuffer;
        case ExportResolution::FullHd: return {1920, 1080};
        case ExportResolution::Uhd: return {3840, 2160};
        case ExportResolution::Custom: break;
    }
    return glm::clamp(settings.custom, glm::ivec2(kMinExportSide), glm::ivec2(kMaxExportSide));
}

float export_ui_scale(float window_view_scale, glm::ivec2 window_framebuffer, glm::ivec2 size) {
    const glm::vec2 ratio = glm::vec2(size) / glm::vec2(glm::max(window_framebuffer, glm::ivec2(1)));
    return std::clamp(window_view_scale * std::min(ratio.x, ratio.y), 0.5f, 4.0f);
}

ExportResult export_picture(const LabState& state, const LabView& view, glm::ivec2 window_framebuffer,
                            const std::filesystem::path& shader_directory, std::time_t now) {
    const glm::ivec2 size = export_size(view.ui.exporting, window_framebuffer);
    UiState ui = view.ui;
    ui.show_panel = ui.exporting.with_panels;
    Image image;
    try {
        PictureRenderer renderer(size, export_ui_scale(view.info().view_scale, window_framebuffer, size), ui.theme,
                                 shader_directory);
        image = renderer.render(state, ui, view.side_pane);
    } catch (const std::runtime_error& e) {  // a ShaderError too
        return {false, {}, std::string("Not saved: ") + e.what()};
    }
    const std::filesystem::path file = unused_export_name(ui.exporting.folder, now, ".png");
    if (const auto error = write_png(file, image)) return {false, {}, "Not saved: " + *error};
    return {true, file, "Saved " + file.string() + " (" + std::to_string(size.x) + "x" + std::to_string(size.y) + ")"};
}

}  // namespace shadelab
