// Labels that never collide (ui/label_layout.h): coincident arrows share one label, and placed
// labels keep off each other, the obstacles and the edges of the view.
#include "ui/label_layout.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

LabelRequest arrow_label(const char* name, glm::vec2 tip, glm::vec3 direction) {
    return {{{name, glm::vec3(1.0f)}}, tip, glm::vec2(direction.x, -direction.y), direction};
}

std::string text(const LabelRequest& label) {
    std::string joined;
    for (const LabelPart& part : label.parts) joined += part.text;
    return joined;
}

}  // namespace

TEST(LabelLayout, ArrowsAlongEachOtherShareOneLabelWithAnEqualsSign) {
    const glm::vec3 up(0.0f, 1.0f, 0.0f), right(1.0f, 0.0f, 0.0f);
    const std::vector<LabelRequest> merged = merge_coincident(
        {arrow_label("n", {100, 100}, up), arrow_label("h", {101, 100}, up), arrow_label("l", {200, 100}, right),
         arrow_label("v", {200, 101}, glm::vec3(0, 0, 1))},
        5.0f);
    ASSERT_EQ(merged.size(), 2u);
    EXPECT_EQ(text(merged[0]), "n = h");  // the same way
    EXPECT_EQ(text(merged[1]), "l, v");   // only meeting on screen
}

TEST(LabelLayout, PlacedLabelsOverlapNeitherEachOtherNorObstaclesAndStayInside) {
    const Rect bounds{{0, 0}, {300, 200}};
    const std::vector<Rect> obstacles{{{150, 0}, {160, 200}}};  // a divider down the middle
    std::vector<LabelRequest> labels;
    for (const char* name : {"n", "l", "v", "r", "h"}) labels.push_back(arrow_label(name, {145, 60}, {0, 1, 0}));
    const std::vector<glm::vec2> sizes(labels.size(), glm::vec2(20, 16));
    const std::vector<LabelPlace> places = place_labels(labels, sizes, bounds, obstacles, {}, 4.0f);
    ASSERT_EQ(places.size(), labels.size());
    for (std::size_t i = 0; i < places.size(); ++i) {
        EXPECT_TRUE(places[i].free) << text(labels[i]);
        EXPECT_TRUE(bounds.contains(places[i].rect)) << text(labels[i]);
        EXPECT_FALSE(places[i].rect.overlaps(obstacles[0])) << text(labels[i]);
        for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(places[i].rect.overlaps(places[j].rect)) << i << " " << j;
    }
}
