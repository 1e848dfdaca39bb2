// Saving a picture of the view from the window: at the window's resolution, 1920x1080, 3840x2160
// or any W x H, with or without the panes, drawn again at that size by PictureRenderer (so labels
// and lines are scaled to the picture), into the export folder under a name that is not taken
// (core/export_paths.h).
#pragma once
#include "ui/lab_view.h"

#include <ctime>
#include <filesystem>
#include <string>

namespace shadelab {

constexpr int kMinExportSide = 16, kMaxExportSide = 8192;
constexpr float kExportCaptionSeconds = 4.0f;  // the caption naming the file: long enough to read a path

glm::ivec2 export_size(const ExportSettings& settings, glm::ivec2 window_framebuffer);

// The UI scale of a picture of another size than the window: the window's view scale (its UI
// scale times pixels per point) grown with the picture, by the smaller of the two side ratios, so
// the picture is the window enlarged; at least 0.5, at most 4 (as --ui-scale).
float export_ui_scale(float window_view_scale, glm::ivec2 window_framebuffer, glm::ivec2 size);

struct ExportResult {
    bool saved = false;
    std::filesystem::path file;  // when saved
    std::string message;         // for the caption: "Saved FILE (WxH)" or "Not saved: why"
};

// Draws the view as the window shows it now (view.ui, view.side_pane) at the chosen size and
// writes it as a PNG into view.ui.exporting.folder. Needs the window's GL context current.
ExportResult export_picture(const LabState& state, const LabView& view, glm::ivec2 window_framebuffer,
                            const std::filesystem::path& shader_directory, std::time_t now);

}  // namespace shadelab
