// What a lesson step shows stays in sight: at every step of every lesson, at the sizes classrooms
// use (1024x768 beamers, 1280x720 and 1440x900 laptops, 1920x1080 projectors), with the panes and
// without, no arrow tip and no label lies behind a pane or outside the view, and no two labels
// overlap. The frames are drawn without antialiasing: it changes no layout, and it is faster.
#include "lessons/lesson_parser.h"
#include "platform/headless_lab.h"
#include "render/shipped_lessons.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

const glm::ivec2 kSizes[] = {{1024, 768}, {1280, 720}, {1440, 900}, {1920, 1080}};

std::string describe(const Rect& r) {
    std::ostringstream text;
    text << "(" << r.min.x << ", " << r.min.y << ")-(" << r.max.x << ", " << r.max.y << ")";
    return text.str();
}

// What is hidden, outside or covered in a frame's layout: one line each.
std::vector<std::string> layout_problems(const FrameInfo& info) {
    std::vector<std::string> problems;
    const Rect view = info.view_rect().grown(0.5f);  // pixel edges: a tip on the last pixel is in
    for (const glm::vec2 tip : info.layout.tips)
        if (!view.contains(tip))
            problems.push_back("an arrow tip at (" + std::to_string(tip.x) + ", " + std::to_string(tip.y) +
                               ") is outside the view " + describe(view));
    const std::vector<PlacedLabel>& labels = info.layout.labels;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (!view.contains(labels[i].rect))
            problems.push_back("label \"" + labels[i].text + "\" " + describe(labels[i].rect) +
                               " is outside the view " + describe(view));
        for (std::size_t j = i + 1; j < labels.size(); ++j)
            if (labels[i].rect.overlaps(labels[j].rect))
                problems.push_back("labels \"" + labels[i].text + "\" and \"" + labels[j].text + "\" overlap");
    }
    const std::vector<PlacedLabel>& legends = info.layout.legends;
    for (std::size_t i = 0; i < legends.size(); ++i) {
        if (!view.contains(legends[i].rect))
            problems.push_back(legends[i].text + " " + describe(legends[i].rect) + " is outside the view " +
                               describe(view));
        for (std::size_t j = i + 1; j < legends.size(); ++j)
            if (legends[i].rect.overlaps(legends[j].rect))
                problems.push_back(legends[i].text + " and " + legends[j].text + " overlap");
        for (const PlacedLabel& label : labels)
            if (label.rect.overlaps(legends[i].rect))
                problems.push_back("label \"" + label.text + "\" and " + legends[i].text + " overlap");
    }
    return problems;
}

class ViewLayoutOfEveryStep : public ::testing::TestWithParam<std::tuple<std::string, glm::ivec2>> {};

}  // namespace

TEST_P(ViewLayoutOfEveryStep, KeepsTipsAndLabelsInSightAndApart) {
    const auto& [file, size] = GetParam();
    const LessonLoadResult loaded = load_lesson(file);
    ASSERT_TRUE(loaded.lesson) << loaded.errors.front();
    std::string error;
    auto lab = HeadlessLab::create(size, find_shader_directory(), error, Look{std::nullopt, Theme::Dark, false});
    ASSERT_TRUE(lab) << error;
    for (const bool panes : {true, false}) {
        for (std::size_t step = 0; step < loaded.lesson->steps.size(); ++step) {
            SCOPED_TRACE(fs::path(file).filename().string() + " step " + std::to_string(step + 1) +
                         (panes ? ", with the panes" : ", without the panes"));
            LabState state;
            lab->open_lesson(*loaded.lesson, LessonOptions{std::nullopt, step, false}, state);
            lab->view().ui.show_panel = panes;
            lab->settled_frame(state);
            const FrameInfo& info = lab->view().info();
            if (state.show.gizmos && info.readout.hit) {
                EXPECT_FALSE(info.layout.tips.empty()) << "no arrows drawn";
            }
            const std::vector<std::string> problems = layout_problems(info);
            EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems.front();
        }
    }
}

// The handout's and the lesson goldens' small pictures: a 400x300 view with both legends (the
// heatmap and a wrong normal transform) puts the colour bar above the arrow legend, both inside.
TEST(ViewLayout, BothLegendsFitANarrowView) {
    const LessonLoadResult loaded = load_lesson(std::string(SHADELAB_SOURCE_DIR) + "/lessons/06-normal-matrix.toml");
    ASSERT_TRUE(loaded.lesson) << loaded.errors.front();
    std::string error;
    auto lab = HeadlessLab::create({400, 300}, find_shader_directory(), error, Look{std::nullopt, Theme::Dark, false});
    ASSERT_TRUE(lab) << error;
    LabState state;
    lab->open_lesson(*loaded.lesson, LessonOptions{std::nullopt, 2, false}, state);  // step 3: the heatmap
    lab->view().ui.show_panel = false;
    lab->settled_frame(state);
    const FrameInfo& info = lab->view().info();
    ASSERT_TRUE(state.show.heatmap);
    ASSERT_EQ(info.layout.legends.size(), 2u) << "the arrow legend and the heatmap's";
    const std::vector<std::string> problems = layout_problems(info);
    EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems.front();
}

// The check must be able to fail: a layout with a tip outside the view and two labels on one spot.
TEST(ViewLayoutCheck, FindsATipOutsideAndLabelsThatOverlap) {
    FrameInfo info;
    info.framebuffer_size = {200, 100};
    info.view = Viewport{{0, 0}, {200, 100}};
    info.layout.tips = {{50.0f, 50.0f}};
    info.layout.labels = {{"n", Rect{{10, 10}, {30, 30}}}, {"l", Rect{{60, 10}, {80, 30}}}};
    EXPECT_TRUE(layout_problems(info).empty());
    info.layout.tips.push_back({250.0f, 50.0f});
    EXPECT_EQ(layout_problems(info).size(), 1u);
    info.layout.labels.push_back({"v", Rect{{20, 20}, {40, 40}}});
    EXPECT_EQ(layout_problems(info).size(), 2u);
    info.layout.labels.push_back({"h", Rect{{190, 90}, {210, 110}}});
    EXPECT_EQ(layout_problems(info).size(), 3u);
    info.layout.legends = {{"a legend", Rect{{100, 60}, {150, 90}}}, {"another", Rect{{140, 80}, {180, 120}}}};
    EXPECT_EQ(layout_problems(info).size(), 5u) << "the second legend leaves the view and overlaps the first";
    info.layout.legends.push_back({"a third", Rect{{5, 5}, {15, 15}}});
    EXPECT_EQ(layout_problems(info).size(), 6u) << "the third covers label n";
}

INSTANTIATE_TEST_SUITE_P(Lessons, ViewLayoutOfEveryStep,
                         ::testing::Combine(::testing::ValuesIn(test::shipped_lesson_files()),
                                            ::testing::ValuesIn(kSizes)),
                         [](const ::testing::TestParamInfo<ViewLayoutOfEveryStep::ParamType>& param) {
                             const glm::ivec2 size = std::get<1>(param.param);
                             return test::lesson_test_name(std::get<0>(param.param)) + "_" + std::to_string(size.x) +
                                    "x" + std::to_string(size.y);
                         });
