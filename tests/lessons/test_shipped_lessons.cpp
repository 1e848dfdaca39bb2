// Every lesson shipped in lessons/ validates, and the set covers the subject.
#include "lessons/lesson_parser.h"

#include <filesystem>
#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

TEST(ShippedLessons, EveryLessonValidates) {
    int lessons = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(SHADELAB_SOURCE_DIR) / "lessons")) {
        if (entry.path().extension() != ".toml") continue;
        ++lessons;
        const LessonLoadResult result = load_lesson(entry.path());
        EXPECT_TRUE(result.lesson) << entry.path();
        for (const std::string& error : result.errors) ADD_FAILURE() << error;
    }
    EXPECT_GE(lessons, 10) << "the subject takes ten lessons, from the welcome tour to the review quiz";
}
