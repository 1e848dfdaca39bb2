// Saving and opening state files from the panel: a saved state opens as it was, a bad file leaves
// the state alone and says where it is wrong, and both keep the recent files (on disk too); files
// dropped on the window open by their kind; a view appended to a lesson is its new last step.
#include "core/read_file.h"
#include "core/recent_files.h"
#include "lessons/lesson_parser.h"
#include "ui/file_actions.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

LabState changed_state() {
    LabState s;
    s.shading = Shading::Gouraud;
    s.exponent = 7.5f;
    s.scale = {2.0f, 0.5f, 1.0f};
    s.pick = Pick{true, {0.0f, 0.6f, 0.8f}};
    s.camera.eye = {1.0f, 2.0f, 2.0f};
    s.show.heatmap = true;
    return s;
}

}  // namespace

TEST(FileActions, ASavedStateOpensAsItWasAndBothAreRecent) {
    TempFolder folder;
    FileSettings files;
    files.recent_list = folder.path() / "state" / "shadelab" / "recent-files";
    const fs::path first = folder.path() / "first.state", second = folder.path() / "second.state";
    save_state_file(changed_state(), first, files);
    EXPECT_FALSE(files.failed) << files.message;
    save_state_file(LabState{}, second, files);
    LabState opened;
    open_state_file(opened, first, files);
    EXPECT_FALSE(files.failed) << files.message;
    EXPECT_EQ(opened, changed_state());
    EXPECT_EQ(files.message, "Opened " + first.string());
    EXPECT_EQ(files.recent, (std::vector<fs::path>{first, second}));
    EXPECT_EQ(read_recent_files(files.recent_list).files, files.recent);  // for the next session

    FileSettings next_session;
    load_recent_files(files.recent_list, next_session);
    EXPECT_EQ(next_session.recent, files.recent);
}

TEST(FileActions, ABadStateFileLeavesTheStateAndNamesTheLine) {
    TempFolder folder;
    const fs::path bad = folder.write("bad.state", "shading=flat\nexponent=lots\n");
    FileSettings files;
    LabState state = changed_state();
    open_state_file(state, bad, files);
    EXPECT_TRUE(files.failed);
    EXPECT_EQ(state, changed_state());  // not even the good first line
    EXPECT_EQ(files.message.rfind(bad.string() + ":2: ", 0), 0u) << files.message;
    EXPECT_TRUE(files.recent.empty());

    const fs::path invalid = folder.write("invalid.state", "camera.near=5\ncamera.far=1\n");
    open_state_file(state, invalid, files);
    EXPECT_TRUE(files.failed);
    EXPECT_EQ(state, changed_state());
    EXPECT_NE(files.message.find("near"), std::string::npos) << files.message;

    open_state_file(state, folder.path() / "missing.state", files);
    EXPECT_TRUE(files.failed);
    EXPECT_NE(files.message.find("cannot open"), std::string::npos) << files.message;
}

TEST(FileActions, ASaveThatFailsSaysWhyAndKeepsNoRecentFile) {
    TempFolder folder;
    FileSettings files;
    save_state_file(LabState{}, folder.path() / "no such folder" / "x.state", files);
    EXPECT_TRUE(files.failed);
    EXPECT_NE(files.message.find("does not exist"), std::string::npos) << files.message;
    EXPECT_TRUE(files.recent.empty());
}

TEST(FileActions, ADroppedFileOpensByItsKind) {
    TempFolder folder;
    const fs::path obj = folder.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const fs::path lesson = folder.write(
        "a.toml", "title = \"A\"\n[[step]]\ntitle = \"S\"\ntext = \"T\"\n[step.state]\nexponent = 9\n");
    const fs::path state_file = folder.write("b.state", "shading=flat\n");
    FileSettings files;
    LabState state;
    std::optional<Lesson> opened;
    const auto open_lesson = [&](Lesson l) { opened = std::move(l); };

    open_file(obj, state, files, open_lesson);
    EXPECT_EQ(state.mesh, obj.string());
    open_file(state_file, state, files, open_lesson);
    EXPECT_EQ(state.shading, Shading::Flat);
    EXPECT_FALSE(opened);
    open_file(lesson, state, files, open_lesson);
    ASSERT_TRUE(opened);
    EXPECT_EQ(opened->title, "A");
    EXPECT_EQ(files.recent, (std::vector<fs::path>{lesson, state_file, obj}));

    opened.reset();
    const fs::path broken = folder.write("broken.toml", "title = \"A\"\n[[step]]\ntitel = \"S\"\n");
    open_file(broken, state, files, open_lesson);
    EXPECT_FALSE(opened);
    EXPECT_TRUE(files.failed);
    EXPECT_EQ(files.message.rfind(broken.string() + ":2:1: ", 0), 0u) << files.message;  // FILE:LINE:COLUMN
}

TEST(FileActions, TheObjFilesBesideALessonAreItsFoldersAndOneLevelDown) {
    TempFolder folder;
    folder.write("lesson.toml", "");
    folder.write("b.obj", "");
    folder.write("models/a.obj", "");
    folder.write("models/notes.txt", "");
    folder.write("models/deep/c.obj", "");  // two levels down: not listed
    EXPECT_EQ(obj_files_beside(folder.path() / "lesson.toml"),
              (std::vector<fs::path>{folder.path() / "b.obj", folder.path() / "models" / "a.obj"}));
}

TEST(FileActions, AViewAppendedToALessonIsItsNewLastStep) {
    TempFolder folder;
    const std::string text = "title = \"A\"\n[[step]]\ntitle = \"S\"\ntext = \"T\"\n";
    const fs::path lesson = folder.write("a.toml", text);
    FileSettings files;
    LabState state;
    state.shading = Shading::Gouraud;
    append_view_to_lesson(state, {"shading"}, {}, lesson, files);
    EXPECT_FALSE(files.failed) << files.message;
    EXPECT_TRUE(files.show_last_step);
    const LessonLoadResult loaded = load_lesson(lesson);
    ASSERT_TRUE(loaded.lesson) << loaded.errors.front();
    ASSERT_EQ(loaded.lesson->steps.size(), 2u);
    EXPECT_EQ(apply_step(LabState{}, *loaded.lesson, 1), state);

    // A lesson that no longer loads is left as it is.
    const std::string broken = "title = \"A\"\n[[step]]\ntitel = \"S\"\n";
    const fs::path bad = folder.write("bad.toml", broken);
    FileSettings bad_files;
    append_view_to_lesson(state, {}, {}, bad, bad_files);
    EXPECT_TRUE(bad_files.failed);
    EXPECT_NE(bad_files.message.find(bad.string() + ":2:1: "), std::string::npos) << bad_files.message;
    std::string error;
    EXPECT_EQ(read_input_file(bad, kLessonFile, error), broken);
}
