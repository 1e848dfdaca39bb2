// A lesson open in the lab reloads when its file changes on disk: the step shown takes its new
// state; a version that does not load keeps the last good one and shows its FILE:LINE:COLUMN error.
#include "lessons/lesson_parser.h"
#include "ui/lesson_pane.h"

#include "support/temp_folder.h"

#include <chrono>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

std::string lesson_text(const std::string& exponent) {
    return "title = \"Reloaded\"\n[[step]]\ntitle = \"One\"\ntext = \"First.\"\n[[step]]\ntitle = \"Two\"\n"
           "text = \"Second.\"\n[step.state]\nexponent = " +
           exponent + "\n";
}

// Rewrites the file with a modification time of its own (a second later than before), as an
// editor's save would give it.
void edit(const fs::path& file, const std::string& text) {
    const auto before = fs::last_write_time(file);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    fs::last_write_time(file, before + std::chrono::seconds(1));
}

// The lesson of lesson_text("8") in a pane, at a step (from 0).
class LessonReload : public ::testing::Test {
protected:
    LessonPane& open_at(std::size_t step) {
        LessonLoadResult loaded = load_lesson(file);
        if (!loaded.lesson) throw std::runtime_error(loaded.errors.front());
        opened = std::make_unique<LessonPane>(*loaded.lesson, LessonOptions{std::nullopt, step, false}, state);
        return *opened;
    }
    TempFolder folder;
    fs::path file = folder.write("reloaded.toml", lesson_text("8"));
    LabState state;
    UiState ui;
    std::unique_ptr<LessonPane> opened;
};

}  // namespace

TEST_F(LessonReload, TheStepShownTakesTheFilesNewStateAndABadVersionIsKeptOut) {
    LessonPane& pane = open_at(1);
    pane.update(state, ui);
    EXPECT_EQ(state.exponent, 8.0f);
    EXPECT_EQ(ui.files.lesson, file);  // where "Append this view" writes
    EXPECT_FALSE(pane.source_changed());

    edit(file, lesson_text("64"));
    EXPECT_TRUE(pane.source_changed());  // the window draws a frame for it
    pane.update(state, ui);
    EXPECT_EQ(state.exponent, 64.0f);
    EXPECT_EQ(pane.player().step(), 1u);  // still the step being edited
    EXPECT_TRUE(pane.reload_error().empty());

    state.exponent = 20.0f;                        // the student moves on from there
    edit(file, lesson_text("64\nexponent = 65"));  // the key twice: it does not load
    pane.update(state, ui);
    EXPECT_EQ(state.exponent, 20.0f);
    EXPECT_EQ(pane.player().lesson().steps[1].state.size(), 1u);  // the last good version
    EXPECT_NE(pane.reload_error().find(file.string() + ":10:"), std::string::npos) << pane.reload_error();
    pane.update(state, ui);  // no change on disk since: nothing loaded again
    EXPECT_EQ(state.exponent, 20.0f);

    edit(file, lesson_text("16"));
    pane.update(state, ui);
    EXPECT_EQ(state.exponent, 16.0f);
    EXPECT_TRUE(pane.reload_error().empty());
}

TEST_F(LessonReload, AfterAViewIsAppendedTheNewLastStepIsShown) {
    LessonPane& pane = open_at(0);
    edit(file, lesson_text("8") + "[[step]]\ntitle = \"Three\"\ntext = \"Third.\"\n[step.state]\nexponent = 3\n");
    ui.files.show_last_step = true;
    pane.update(state, ui);
    EXPECT_EQ(pane.player().step(), 2u);
    EXPECT_EQ(state.exponent, 3.0f);
    EXPECT_FALSE(ui.files.show_last_step);
}
