#include "core/undo_history.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

LabState with_exponent(float exponent) {
    LabState s;
    s.exponent = exponent;
    return s;
}

}  // namespace

TEST(UndoHistory, UndoAndRedoWalkBackAndForthThroughTheSteps) {
    UndoHistory history;
    LabState s;
    history.record(s);
    s.shading = Shading::Flat;
    history.record(s);
    s.show.heatmap = true;
    history.record(s);
    ASSERT_EQ(history.undo_steps(), 2u);

    ASSERT_TRUE(history.undo(s));
    EXPECT_EQ(s.shading, Shading::Flat);
    EXPECT_FALSE(s.show.heatmap);
    ASSERT_TRUE(history.undo(s));
    EXPECT_EQ(s, LabState{});
    EXPECT_FALSE(history.undo(s));  // nothing before the first state
    EXPECT_EQ(s, LabState{});

    ASSERT_TRUE(history.redo(s));
    EXPECT_EQ(s.shading, Shading::Flat);
    ASSERT_TRUE(history.redo(s));
    EXPECT_TRUE(s.show.heatmap);
    EXPECT_FALSE(history.redo(s));
}

TEST(UndoHistory, AFrameWithoutAChangeIsNoStep) {
    UndoHistory history;
    const LabState s;
    for (int frame = 0; frame < 10; ++frame) history.record(s);
    EXPECT_EQ(history.undo_steps(), 0u);
}

TEST(UndoHistory, AGestureOverManyFramesIsOneStep) {
    UndoHistory history;
    history.record(with_exponent(32.0f));
    for (float e = 33.0f; e < 64.0f; e += 1.0f) history.record(with_exponent(e), true);  // a slider held
    history.record(with_exponent(64.0f));                                                // and let go
    EXPECT_EQ(history.undo_steps(), 1u);
    LabState s = with_exponent(64.0f);
    ASSERT_TRUE(history.undo(s));
    EXPECT_EQ(s.exponent, 32.0f);
}

TEST(UndoHistory, UndoInTheMiddleOfAGestureUndoesIt) {
    UndoHistory history;
    history.record(with_exponent(32.0f));
    history.record(with_exponent(40.0f), true);
    LabState s = with_exponent(48.0f);  // still changing when Ctrl+Z comes
    ASSERT_TRUE(history.undo(s));
    EXPECT_EQ(s.exponent, 32.0f);
    ASSERT_TRUE(history.redo(s));
    EXPECT_EQ(s.exponent, 48.0f);
}

TEST(UndoHistory, ANewChangeForgetsWhatWasUndone) {
    UndoHistory history;
    LabState s;
    history.record(s);
    s.shading = Shading::Flat;
    history.record(s);
    ASSERT_TRUE(history.undo(s));
    s.lighting = Lighting::BlinnPhong;
    history.record(s);
    EXPECT_FALSE(history.redo(s));
    EXPECT_EQ(s.shading, Shading::Phong);
    EXPECT_EQ(s.lighting, Lighting::BlinnPhong);
}

TEST(UndoHistory, KeepsTheNewestStepsUpToItsBound) {
    UndoHistory history;
    for (std::size_t i = 0; i <= kMaxUndoSteps + 10; ++i) history.record(with_exponent(float(i + 1)));
    EXPECT_EQ(history.undo_steps(), kMaxUndoSteps);
    LabState s = with_exponent(float(kMaxUndoSteps + 11));
    while (history.undo(s)) {}
    EXPECT_EQ(s.exponent, 11.0f);  // the first ten steps were forgotten
}
