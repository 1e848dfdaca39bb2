// The lessons beside one: the folder's lesson files in name order with their titles; files that
// are not valid lessons are left out.
#include "lessons/lesson_shelf.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

std::string lesson_titled(const std::string& title) {
    return "title = \"" + title + "\"\nsummary = \"s\"\n[[step]]\ntitle = \"t\"\ntext = \"x\"\n";
}

}  // namespace

TEST(LessonShelf, ListsTheFolderInNameOrderAndSkipsBrokenFiles) {
    TempFolder folder;
    const auto second = folder.write("02-b.toml", lesson_titled("Second"));
    const auto first = folder.write("01-a.toml", lesson_titled("First"));
    folder.write("03-broken.toml", "title = ");
    folder.write("notes.txt", lesson_titled("Not a lesson file"));
    const std::vector<ShelfEntry> shelf = lessons_beside(second);
    ASSERT_EQ(shelf.size(), 2u);
    EXPECT_EQ(shelf[0].title, "First");
    EXPECT_EQ(shelf[1].title, "Second");
    EXPECT_EQ(shelf_index(shelf, first), 0u);
    EXPECT_EQ(shelf_index(shelf, folder.path() / "." / "02-b.toml"), 1u);  // however it is named
    EXPECT_EQ(shelf_index(shelf, folder.path() / "03-broken.toml"), shelf.size());
}

TEST(LessonShelf, TheShippedLessonsAreInTeachingOrder) {
    const std::vector<ShelfEntry> shelf = lessons_beside(std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons" /
                                                         "01-welcome.toml");
    ASSERT_GE(shelf.size(), 9u);
    EXPECT_EQ(shelf.front().file.filename(), "01-welcome.toml");
    const std::string last = shelf.back().file.filename().string();
    EXPECT_NE(last.find("-review-quiz.toml"), std::string::npos) << last << ": the review quiz comes last";
}
