// The lesson and classroom options of the window and `render`: --lesson, --step, --ui-scale,
// --present, --high-contrast, --teacher-notes, and their bad input.
#include "cli/cli_fixture.h"
#include "core/png_io.h"

namespace shadelab::test {
namespace {

using LessonOptions = CliTest;

const std::string kLesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/03-blinn-phong-halfway.toml";

TEST_F(LessonOptions, AMissingLessonIsNamed) {
    EXPECT_BAD_INPUT(shadelab({"render", "--lesson", "no-such.toml", "--out", "a.png"}),
                     "shadelab render: --lesson no-such.toml: cannot open");
}

TEST_F(LessonOptions, AStepPastTheLessonSaysWhichStepsThereAre) {
    EXPECT_BAD_INPUT(shadelab({"render", "--lesson", kLesson, "--step", "11", "--out", "a.png"}),
                     "shadelab render: --step 11 is not accepted: " + kLesson + " has steps 1 to 10");
    EXPECT_BAD_INPUT(shadelab({"render", "--lesson", kLesson, "--step", "0", "--out", "a.png"}),
                     "--step 0 is not accepted");
}

TEST_F(LessonOptions, AStepWithoutALessonIsRefused) {
    EXPECT_BAD_INPUT(shadelab({"render", "--step", "2", "--out", "a.png"}),
                     "shadelab render: --step needs a lesson: --lesson FILE.toml or --state FILE.toml");
}

TEST_F(LessonOptions, TheUiScaleHasARange) {
    for (const char* scale : {"0.2", "5", "big"})
        EXPECT_BAD_INPUT(shadelab({"render", "--ui", "--ui-scale", scale, "--out", "a.png"}),
                         "shadelab render: --ui-scale '" + std::string(scale) +
                             "' is not accepted: expected a number from 0.5 to 4");
}

TEST_F(LessonOptions, TheLessonPaneIsDrawnBesideTheViewWithUi) {
    const auto plain = shadelab(
        {"render", "--lesson", kLesson, "--step", "3", "--size", "1000x600", "--out", "view.png"});
    const auto with_pane = shadelab(
        {"render", "--ui", "--lesson", kLesson, "--step", "3", "--size", "1000x600", "--out", "ui.png"});
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    ASSERT_EQ(with_pane.exit_code, 0) << with_pane.err;
    const auto view = read_png(path("view.png")), ui = read_png(path("ui.png"));
    ASSERT_TRUE(view && ui);
    // At the left edge, halfway down: the background of the 3D view alone, the pane's window with --ui.
    EXPECT_NE(view->color(4, 300), ui->color(4, 300));
}

TEST_F(LessonOptions, PresenterModeIsHighContrast) {
    const auto dark = shadelab({"render", "--ui", "--lesson", kLesson, "--size", "1200x700", "--out", "dark.png"});
    const auto present = shadelab(
        {"render", "--ui", "--present", "--lesson", kLesson, "--size", "1200x700", "--out", "present.png"});
    ASSERT_EQ(dark.exit_code, 0) << dark.err;
    ASSERT_EQ(present.exit_code, 0) << present.err;
    const auto a = read_png(path("dark.png")), b = read_png(path("present.png"));
    ASSERT_TRUE(a && b);
    // The lesson pane's background, low on its left edge: translucent dark grey, then pure black.
    EXPECT_EQ(b->color(3, 690), glm::vec3(0.0f));
    EXPECT_NE(a->color(3, 690), glm::vec3(0.0f));
}

}  // namespace
}  // namespace shadelab::test
