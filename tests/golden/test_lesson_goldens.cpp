// Lesson goldens: every step of every lesson in lessons/*.toml has a reviewed image,
// tests/golden/lessons/<lesson-stem>-stepNN.png. One test per lesson runs the real executable,
// `shadelab shots LESSON --out-dir <golden-output>/lessons --size 400x300`, and compares each step's
// shot with its golden (same tolerance and budget as the other goldens). A step without a golden
// fails, and so does a golden for a step or a lesson that no longer exists (a stale file), a
// missing folder of goldens, or a lessons folder with no lesson in it.
// With SHADELAB_UPDATE_GOLDENS=1 the shots become the goldens and stale goldens are removed:
// look at every one before committing it.
#include "core/png_io.h"
#include "golden/golden_support.h"
#include "lessons/lesson_parser.h"
#include "support/run_process.h"

#include <algorithm>
#include <cctype>
#include <gtest/gtest.h>
#include <set>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

const fs::path kLessonDir = fs::path(SHADELAB_SOURCE_DIR) / "lessons";
const fs::path kLessonGoldenDir = test::golden_directory() / "lessons";
const fs::path kShotDir = fs::path(SHADELAB_GOLDEN_OUTPUT) / "lessons";
const std::string kShotSize = "400x300";

std::vector<std::string> lesson_stems() {
    std::vector<std::string> stems;
    for (const auto& entry : fs::directory_iterator(kLessonDir))
        if (entry.path().extension() == ".toml") stems.push_back(entry.path().stem().string());
    std::sort(stems.begin(), stems.end());
    return stems;
}

// The name `shadelab shots` gives a step's image: <lesson-stem>-stepNN.png, counting from 1.
std::string shot_file_name(const std::string& stem, std::size_t step) {
    const std::string number = std::to_string(step + 1);
    return stem + "-step" + (number.size() < 2 ? "0" : "") + number + ".png";
}

// Files in folder named <stem>-step*.png (goldens, or shots of that lesson).
std::set<std::string> step_images_of(const fs::path& folder, const std::string& stem) {
    std::set<std::string> names;
    if (!fs::is_directory(folder)) return names;
    const std::string prefix = stem + "-step";
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(prefix, 0) == 0 && name.size() > 4 && name.substr(name.size() - 4) == ".png") names.insert(name);
    }
    return names;
}

std::string test_name_for(const std::string& stem) {
    std::string name = stem;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

}  // namespace

class LessonGoldens : public ::testing::TestWithParam<std::string> {};

TEST_P(LessonGoldens, EveryStepMatchesItsReviewedImage) {
    const std::string stem = GetParam();
    const fs::path lesson_file = kLessonDir / (stem + ".toml");
    const LessonLoadResult loaded = load_lesson(lesson_file);
    ASSERT_TRUE(loaded.lesson) << loaded.errors.front();
    const std::vector<Step>& steps = loaded.lesson->steps;

    // Last run's shots and failure images of this lesson go first, so nothing old is compared.
    fs::create_directories(kShotDir);
    for (const auto& entry : fs::directory_iterator(kShotDir))
        if (entry.path().filename().string().rfind(stem + "-step", 0) == 0) fs::remove(entry.path());

    const test::ProcessResult run = test::run_process(
        SHADELAB_EXE, {"shots", lesson_file.string(), "--out-dir", kShotDir.string(), "--size", kShotSize}, {},
        std::chrono::seconds(300));
    ASSERT_EQ(run.exit_code, 0) << "shadelab shots " << lesson_file.string() << " failed (signal " << run.signal
                                << (run.timed_out ? ", timed out" : "") << "):\n"
                                << run.err;

    std::set<std::string> expected_goldens;
    if (test::updating_goldens()) fs::create_directories(kLessonGoldenDir);
    for (std::size_t step = 0; step < steps.size(); ++step) {
        const std::string file_name = shot_file_name(stem, step);
        expected_goldens.insert(file_name);
        SCOPED_TRACE("step " + std::to_string(step + 1) + " \"" + steps[step].title + "\" of " + lesson_file.string());
        const auto actual = read_png(kShotDir / file_name);
        if (!actual) {
            ADD_FAILURE() << "shadelab shots wrote no readable " << (kShotDir / file_name).string();
            continue;
        }
        const fs::path golden_file = kLessonGoldenDir / file_name;
        if (test::updating_goldens()) {
            EXPECT_FALSE(write_png(golden_file, *actual)) << "cannot write " << golden_file.string();
            std::cout << "updated " << golden_file.string() << "\n";
            continue;
        }
        const std::string name = file_name.substr(0, file_name.size() - 4);
        const std::string problem = test::compare_with_golden(golden_file, *actual, kShotDir, name);
        EXPECT_TRUE(problem.empty()) << problem;
    }

    for (const std::string& golden : step_images_of(kLessonGoldenDir, stem)) {
        if (expected_goldens.count(golden)) continue;
        const fs::path stale = kLessonGoldenDir / golden;
        if (test::updating_goldens()) {
            fs::remove(stale);
            std::cout << "removed stale " << stale.string() << "\n";
        } else {
            ADD_FAILURE() << "stale golden " << stale.string() << ": " << lesson_file.string() << " has "
                          << steps.size() << " steps; remove it or run ./lab update-goldens";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Lessons, LessonGoldens, ::testing::ValuesIn(lesson_stems()),
                         [](const ::testing::TestParamInfo<std::string>& lesson) {
                             return test_name_for(lesson.param);
                         });

// Without lessons there would be no test above to fail.
TEST(LessonGoldenFiles, ThereAreLessonsToShoot) {
    EXPECT_FALSE(lesson_stems().empty()) << "no lesson in " << kLessonDir.string();
}

// A golden whose lesson file is gone (renamed or deleted) belongs to no test above.
TEST(LessonGoldenFiles, EachBelongsToALesson) {
    const std::vector<std::string> stems = lesson_stems();
    ASSERT_TRUE(fs::is_directory(kLessonGoldenDir) || test::updating_goldens())
        << kLessonGoldenDir.string() << " is missing: run ./lab update-goldens and review the images";
    if (!fs::is_directory(kLessonGoldenDir)) return;  // updating: the lesson tests create it
    for (const auto& entry : fs::directory_iterator(kLessonGoldenDir)) {
        const std::string name = entry.path().filename().string();
        const bool has_lesson = std::any_of(
            stems.begin(), stems.end(), [&](const std::string& stem) { return name.rfind(stem + "-step", 0) == 0; });
        if (has_lesson) continue;
        if (test::updating_goldens()) {
            fs::remove(entry.path());
            std::cout << "removed stale " << entry.path().string() << "\n";
        } else {
            ADD_FAILURE() << "stale golden " << entry.path().string() << ": no lesson in " << kLessonDir.string()
                          << " is named by its prefix; remove it or run ./lab update-goldens";
        }
    }
}
