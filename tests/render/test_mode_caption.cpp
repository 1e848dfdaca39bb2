// Saying what changed: a key that changes a mode shows a caption of the new mode in the view for
// kCaptionSeconds (ImGui's clock), and a frame that changes no mode starts none.
#include "platform/headless_lab.h"
#include "ui/keys.h"
#include "ui/mode_caption.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(ModeCaption, NamesTheNewModeOfWhatChanged) {
    LabState before;
    EXPECT_EQ(mode_caption(before, before), "");
    LabState after = before;
    after.space = Space::Clip;
    EXPECT_EQ(mode_caption(before, after), "Clip space: don't light here");
    after.lighting = before.lighting == Lighting::Phong ? Lighting::BlinnPhong : Lighting::Phong;
    const std::string both = mode_caption(before, after);
    EXPECT_NE(both.find("lighting"), std::string::npos) << both;
    EXPECT_NE(both.find("Clip space"), std::string::npos) << both;
}

// The compare view names what each part shows: both halves, or the three shading bands left to right,
// also when only compare.three changes.
TEST(ModeCaption, NamesTheHalvesOrTheThreeShadingBands) {
    LabState before;
    LabState after = before;
    after.compare.what = Compare::Shading;
    EXPECT_EQ(mode_caption(before, after), "Compare view: Gouraud shading on the left, Phong shading on the right");
    LabState three = after;
    three.compare.three = true;
    EXPECT_EQ(mode_caption(after, three),
              "Compare view: flat shading, Gouraud shading and Phong shading, left to right");
    EXPECT_EQ(mode_caption(three, after), "Compare view: Gouraud shading on the left, Phong shading on the right");
}

TEST(ModeCaption, AKeyShowsItForAMomentAndItIsDrawnInThePicture) {
    std::string error;
    auto lab = HeadlessLab::create({640, 480}, find_shader_directory(), error, Look{1.0f, Theme::Dark, false});
    ASSERT_TRUE(lab) << error;
    lab->view().ui.show_panel = false;
    LabState state;
    lab->settled_frame(state);
    EXPECT_EQ(lab->view().ui.caption.seconds_left, 0.0f);

    lab->view().ui.keys_pressed.push_back({keys::letter('s')});  // the next space
    const Image captioned = lab->settled_frame(state);
    EXPECT_EQ(state.space, Space::Clip) << "S no longer steps from eye to clip space";
    EXPECT_EQ(lab->view().ui.caption.text, "Clip space: don't light here");

    for (int frame = 0; frame < int(kCaptionSeconds * 60.0f) + 1; ++frame) lab->frame(state);
    EXPECT_LE(lab->view().ui.caption.seconds_left, 0.0f) << "the caption outlasts its time";
    const Image gone = lab->frame(state);  // the same state, without the caption
    EXPECT_TRUE(gone.rgba != captioned.rgba) << "the caption is not in the picture";
}
