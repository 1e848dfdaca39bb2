// Saving a picture of the view: drawn again at the size chosen through the same frame path, so at
// the window's size it is the window's frame, and at twice the size its labels are twice as tall;
// the file lands in the export folder under a new name each time, and the ImGui context of the
// window stays current. An animation recorded from the window is a GIF of the frames chosen.
#include "core/png_io.h"
#include "platform/headless_lab.h"
#include "support/gif_reader.h"
#include "support/temp_folder.h"
#include "ui/animation_export.h"
#include "ui/picture_export.h"
#include "ui/picture_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

using namespace shadelab;

namespace {

constexpr glm::ivec2 kWindow{640, 360};

struct Window {
    std::unique_ptr<HeadlessLab> lab;
    LabState state;
};

// A "window": the headless lab at kWindow with a pick, so the arrows and their labels are drawn.
Window open_window() {
    std::string error;
    Window w{HeadlessLab::create(kWindow, find_shader_directory(), error), {}};
    EXPECT_TRUE(w.lab) << error;
    w.state.pick = Pick{true, glm::normalize(glm::vec3(0.35f, 0.3f, 0.88f))};
    if (w.lab) w.lab->settled_frame(w.state);
    return w;
}

// Exports of w go into folder at size.
void export_at(Window& w, const TempFolder& folder, glm::ivec2 size) {
    ExportSettings& exporting = w.lab->view().ui.exporting;
    exporting.folder = folder.path();
    exporting.resolution = ExportResolution::Custom;
    exporting.custom = size;
}

float label_height(const FrameInfo& info, const std::string& text) {
    for (const PlacedLabel& label : info.layout.labels)
        if (label.text == text) return label.rect.size().y;
    ADD_FAILURE() << "no label " << text;
    return 0.0f;
}

}  // namespace

TEST(PictureExport, AtTheWindowsSizeItIsTheWindowsFrame) {
    Window w = open_window();
    ASSERT_TRUE(w.lab);
    const Image shown = w.lab->settled_frame(w.state);
    const LabView& view = w.lab->view();
    PictureRenderer renderer(kWindow, export_ui_scale(view.info().view_scale, kWindow, kWindow), view.ui.theme,
                             find_shader_directory());
    const Image picture = renderer.render(w.state, view.ui, nullptr);
    ASSERT_EQ(picture.width, kWindow.x);
    ASSERT_EQ(picture.height, kWindow.y);
    // The same pixels, but for a few of the legend's blended swatches that round one level apart.
    int largest = 0;
    for (std::size_t i = 0; i < shown.rgba.size(); ++i)
        largest = std::max(largest, std::abs(int(picture.rgba[i]) - int(shown.rgba[i])));
    EXPECT_LE(largest, 2);
}

TEST(PictureExport, LabelsAndScaleGrowWithThePicture) {
    Window w = open_window();
    ASSERT_TRUE(w.lab);
    const LabView& view = w.lab->view();
    EXPECT_EQ(export_ui_scale(view.info().view_scale, kWindow, {1280, 720}), 2.0f * view.info().view_scale);
    UiState ui = view.ui;
    ui.show_panel = false;
    PictureRenderer small({1280, 720}, export_ui_scale(view.info().view_scale, kWindow, {1280, 720}), ui.theme,
                          find_shader_directory());
    EXPECT_EQ(small.render(w.state, ui, nullptr).width, 1280);
    const float small_label = label_height(small.info(), "n");
    PictureRenderer large({2560, 1440}, export_ui_scale(view.info().view_scale, kWindow, {2560, 1440}), ui.theme,
                          find_shader_directory());
    const Image picture = large.render(w.state, ui, nullptr);
    EXPECT_EQ(picture.width, 2560);
    EXPECT_EQ(picture.height, 1440);
    const float large_label = label_height(large.info(), "n");
    EXPECT_NEAR(large_label / small_label, 2.0f, 0.1f) << small_label << " then " << large_label;
}

TEST(PictureExport, SavesAPngOfTheChosenSizeUnderANewNameEachTime) {
    Window w = open_window();
    ASSERT_TRUE(w.lab);
    TempFolder folder;
    export_at(w, folder, {320, 200});
    LabView& view = w.lab->view();
    ImGuiContext* const window_context = ImGui::GetCurrentContext();
    const ExportResult first = export_picture(w.state, view, kWindow, find_shader_directory(), 1765782309);
    ASSERT_TRUE(first.saved) << first.message;
    EXPECT_EQ(ImGui::GetCurrentContext(), window_context);
    EXPECT_EQ(first.message, "Saved " + first.file.string() + " (320x200)");
    const auto image = read_png(first.file);
    ASSERT_TRUE(image);
    EXPECT_EQ(image->width, 320);
    EXPECT_EQ(image->height, 200);
    const ExportResult second = export_picture(w.state, view, kWindow, find_shader_directory(), 1765782309);
    ASSERT_TRUE(second.saved) << second.message;
    EXPECT_NE(second.file, first.file);
    EXPECT_EQ(file_names_in(folder.path()).size(), 2u);
}

TEST(PictureExport, AFolderThatIsNotThereIsSaidAndNothingIsWritten) {
    Window w = open_window();
    ASSERT_TRUE(w.lab);
    TempFolder folder;
    LabView& view = w.lab->view();
    view.ui.exporting.folder = folder.path() / "gone";
    const ExportResult result = export_picture(w.state, view, kWindow, find_shader_directory(), 0);
    EXPECT_FALSE(result.saved);
    EXPECT_EQ(result.message.rfind("Not saved: ", 0), 0u) << result.message;
    EXPECT_NE(result.message.find("does not exist"), std::string::npos) << result.message;
    EXPECT_TRUE(file_names_in(folder.path()).empty());
}

TEST(PictureExport, RecordsTheChosenAnimationAsAGifInTheExportFolder) {
    Window w = open_window();
    ASSERT_TRUE(w.lab);
    TempFolder folder;
    export_at(w, folder, {160, 120});
    LabView& view = w.lab->view();
    view.ui.recording.kind = AnimationKind::Toggle;
    view.ui.recording.toggle = "shading=flat,phong";
    view.ui.recording.frames = 4;
    view.ui.recording.fps = 10;
    const ExportResult result = export_animation(w.state, view, kWindow, find_shader_directory(), 0);
    ASSERT_TRUE(result.saved) << result.message;
    EXPECT_EQ(result.file.extension(), ".gif");
    EXPECT_EQ(result.message, "Recorded " + result.file.string() + " (4 frames, 160x120)");
    std::ifstream in(result.file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto gif = decode_gif(bytes);
    ASSERT_TRUE(gif);
    ASSERT_EQ(gif->frames.size(), 4u);
    EXPECT_EQ(gif->width, 160);
    EXPECT_EQ(gif->delays, (std::vector<int>{10, 10, 10, 10}));
    EXPECT_EQ(gif->frames[0].rgba, gif->frames[1].rgba);  // flat, flat
    EXPECT_NE(gif->frames[1].rgba, gif->frames[2].rgba);  // then phong
}

TEST(PictureExport, ARecordingTooLargeOrMalformedIsRefusedAndNothingIsWritten) {
    Window w = open_window();
    ASSERT_TRUE(w.lab);
    TempFolder folder;
    LabView& view = w.lab->view();
    view.ui.exporting.folder = folder.path();
    view.ui.exporting.resolution = ExportResolution::Uhd;
    EXPECT_EQ(export_animation(w.state, view, kWindow, find_shader_directory(), 0).message,
              "Not recorded: 3840x2160 is too large to record (at most 1920x1080): choose a smaller size");
    view.ui.exporting.resolution = ExportResolution::Window;
    view.ui.recording.kind = AnimationKind::Sweep;
    view.ui.recording.sweep = "shading=1..2";
    EXPECT_EQ(export_animation(w.state, view, kWindow, find_shader_directory(), 0)
                  .message.rfind("Not recorded: cannot sweep 'shading'", 0),
              0u);
    EXPECT_TRUE(file_names_in(folder.path()).empty());
}
