// The lesson player: steps replace the state with their own, tasks and questions mark steps
// passed, and progress is saved as it changes and read back by the next player (a new session).
#include "lessons/lesson_parser.h"
#include "lessons/lesson_player.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

constexpr const char* kLesson = R"(
title = "Blinn-Phong"
summary = "Two steps and a question."

[[step]]
title = "Set alpha'"
text = "Drag *alpha'*."
highlight = ["blinn_exponent"]
[step.state]
lighting = "blinn-phong"
blinn_exponent = 32
[step.check]
type = "task"
task = "Make alpha' at least 100."
[[step.check.require]]
key = "blinn_exponent"
min = 100

[[step]]
title = "Flat"
text = "Facets."
[step.state]
shading = "flat"

[[step]]
title = "Quiz"
text = "Which?"
[step.check]
type = "choice"
question = "Which matrix?"
[[step.check.answer]]
text = "M"
explanation = "Not under a nonuniform scale."
[[step.check.answer]]
text = "M^-T"
correct = true
)";

Lesson lesson_in(const TempFolder& folder) {
    LessonLoadResult loaded = load_lesson(folder.write("blinn.toml", kLesson));
    if (!loaded.lesson) throw std::runtime_error(loaded.errors.front());
    return *loaded.lesson;
}

}  // namespace

TEST(LessonPlayer, EachStepReplacesTheStateWithItsOwn) {
    TempFolder folder;
    LessonPlayer player(lesson_in(folder), std::nullopt);
    LabState state;
    player.go_to(0, state);
    EXPECT_EQ(state.lighting, Lighting::BlinnPhong);
    state.exponent = 3.0f;  // the student plays
    player.next(state);
    EXPECT_EQ(player.step(), 1u);
    EXPECT_EQ(state.shading, Shading::Flat);
    EXPECT_EQ(state.lighting, LabState{}.lighting);  // nothing of step 1 is left
    EXPECT_EQ(state.exponent, LabState{}.exponent);
    state.shading = Shading::Phong;
    player.reset_step(state);
    EXPECT_EQ(state.shading, Shading::Flat);
}

TEST(LessonPlayer, StepsAreClampedToTheLesson) {
    TempFolder folder;
    LessonPlayer player(lesson_in(folder), std::nullopt);
    LabState state;
    player.go_to(99, state);
    EXPECT_EQ(player.step(), 2u);
    player.next(state);
    EXPECT_EQ(player.step(), 2u);
    player.go_to(0, state);
    player.previous(state);
    EXPECT_EQ(player.step(), 0u);
}

TEST(LessonPlayer, ATaskPassesWhenItsConditionHoldsAndStaysPassed) {
    TempFolder folder;
    LessonPlayer player(lesson_in(folder), std::nullopt);
    LabState state;
    player.go_to(0, state);
    const CheckResult* result = player.update_task(state, PickReadouts{});
    ASSERT_NE(result, nullptr);
    EXPECT_FALSE(result->passed);
    EXPECT_EQ(result->requirements.at(0).message(), "blinn_exponent is 32, needs at least 100");
    EXPECT_FALSE(player.passed(0));
    state.blinn_exponent = 120.0f;
    EXPECT_TRUE(player.update_task(state, PickReadouts{})->passed);
    EXPECT_TRUE(player.passed(0));
    state.blinn_exponent = 10.0f;  // undoing it later does not take the pass away
    EXPECT_FALSE(player.update_task(state, PickReadouts{})->passed);
    EXPECT_TRUE(player.passed(0));
    player.next(state);
    EXPECT_EQ(player.update_task(state, PickReadouts{}), nullptr);  // no check on step 2
}

TEST(LessonPlayer, AnswersSayWhetherTheyAreRightAndWhy) {
    TempFolder folder;
    LessonPlayer player(lesson_in(folder), std::nullopt);
    LabState state;
    player.go_to(0, state);
    EXPECT_THROW(player.answer(0), std::logic_error);  // step 1 is a task
    player.go_to(2, state);
    const QuestionResult wrong = player.answer(0);
    EXPECT_FALSE(wrong.correct);
    EXPECT_EQ(wrong.explanation, "Not under a nonuniform scale.");
    EXPECT_EQ(player.chosen_answer(), 0u);
    EXPECT_FALSE(player.passed(2));
    EXPECT_TRUE(player.answer(1).correct);
    EXPECT_TRUE(player.passed(2));
    EXPECT_THROW(player.answer(2), std::out_of_range);
    EXPECT_EQ(player.passed_count(), 1u);
    EXPECT_EQ(player.check_count(), 2u);
}

TEST(LessonPlayer, ProgressIsSavedAndTheNextSessionResumesThere) {
    TempFolder folder;
    const auto progress = folder.path() / "data" / "progress.toml";
    {
        LessonPlayer player(lesson_in(folder), progress);
        EXPECT_EQ(player.resume_step(), 0u);
        LabState state;
        player.go_to(2, state);
        player.answer(1);
        EXPECT_FALSE(player.save_problem()) << *player.save_problem();
        EXPECT_FALSE(player.progress_notice()) << *player.progress_notice();
    }
    LessonPlayer again(lesson_in(folder), progress);
    EXPECT_EQ(again.resume_step(), 2u);
    EXPECT_TRUE(again.passed(2));
    EXPECT_FALSE(again.passed(0));
}

TEST(LessonPlayer, WithoutAProgressFileNothingIsWritten) {
    TempFolder folder;
    LessonPlayer player(lesson_in(folder), std::nullopt);
    LabState state;
    player.go_to(2, state);
    player.answer(1);
    EXPECT_TRUE(player.passed(2));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()), {}), 1);  // only the lesson
}

TEST(LessonPlayer, AnUnwritableProgressFileIsReportedNotFatal) {
    TempFolder folder;
    const auto blocker = folder.write("not-a-folder", "x");
    LessonPlayer player(lesson_in(folder), blocker / "progress.toml");
    LabState state;
    player.go_to(1, state);
    ASSERT_TRUE(player.save_problem());
    EXPECT_EQ(player.save_problem()->rfind("Progress not saved: ", 0), 0u) << *player.save_problem();
    EXPECT_NE(player.save_problem()->find(blocker.string()), std::string::npos) << *player.save_problem();
    EXPECT_EQ(player.step(), 1u);
}

TEST(LessonPlayer, ABadProgressEntryIsDroppedTheOthersKeptAndTheStudentTold) {
    TempFolder folder;
    const auto progress = folder.write("progress.toml", "version = 1\n"
                                                        "[[lesson]]\npath = \"/other.toml\"\nstep_reached = 2\n"
                                                        "[[lesson]]\npath = \"/bad.toml\"\nstep_reached = -1\n");
    LessonPlayer player(lesson_in(folder), progress);
    ASSERT_TRUE(player.progress_notice());
    EXPECT_EQ(player.progress_notice()->rfind("1 of the lessons in your saved progress was dropped (", 0), 0u)
        << *player.progress_notice();
    EXPECT_NE(player.progress_notice()->find("; the other 1 are kept. The file as it was is kept as " +
                                             progress.string() + ".bad-"),
              std::string::npos)
        << *player.progress_notice();
    // The file now holds what was kept (and this lesson, started), at once.
    const ProgressLoadResult now = load_progress(progress);
    EXPECT_EQ(now.problems, std::vector<std::string>{});
    EXPECT_EQ(now.progress.lessons.count("/other.toml"), 1u);
    EXPECT_EQ(now.progress.lessons.at("/other.toml").step_reached, 2u);
    EXPECT_EQ(now.progress.lessons.count("/bad.toml"), 0u);
    LessonPlayer again(lesson_in(folder), progress);
    EXPECT_FALSE(again.progress_notice()) << "told once: the file is sound again";
}
