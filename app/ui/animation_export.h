// Recording an animation from the window: the View group's Record part (an orbit, a sweep or a
// toggle, its frames and fps) drawn frame by frame by PictureRenderer at the picture's size, with
// its panes or not, encoded as a GIF (core/gif_file.h) into the export folder under a name not
// taken before. The window shows nothing new while it records; the caption then says where it went.
#pragma once
#include "ui/picture_export.h"

namespace shadelab {

// The animation the settings describe; nullopt and a message saying what is wrong.
std::optional<Animation> chosen_animation(const RecordSettings& settings, std::string& error);

// Needs the window's GL context current.
ExportResult export_animation(const LabState& state, const LabView& view, glm::ivec2 window_framebuffer,
                              const std::filesystem::path& shader_directory, std::time_t now);

}  // namespace shadelab
