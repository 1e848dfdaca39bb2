// Progress survives a killed process: a child saves progress over and over and is killed with
// SIGKILL at a random moment, many times; after each kill the file must still load cleanly and
// hold one complete snapshot, at least as new as the last save the child reported finished.
#include "lessons/progress.h"

#include "temp_folder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <random>
#include <signal.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

// Big enough (about 20 kB) that a save takes a while to write.
Progress snapshot(std::size_t generation) {
    Progress p;
    for (std::size_t lesson = 0; lesson < 200; ++lesson) {
        LessonProgress& l = p.lessons["/lessons/lesson_" + std::to_string(lesson) + ".toml"];
        l.step_reached = generation;
        for (std::size_t step = 0; step < lesson % 12; ++step) l.passed_checks.insert(step);
    }
    return p;
}

// Saves generations 1, 2, 3, ... until killed, writing one byte to done after each save.
[[noreturn]] void save_forever(const fs::path& file, int done) {
    for (std::size_t generation = 1;; ++generation) {
        if (save_progress(snapshot(generation), file)) ::_exit(1);
        const char saved = 1;
        if (::write(done, &saved, 1) != 1) ::_exit(1);
    }
}

}  // namespace

TEST(ProgressKilled, EverySavedFileParsesAfterAKill) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    constexpr int kTimedSaves = 3;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kTimedSaves; ++i) ASSERT_EQ(save_progress(snapshot(0), file), std::nullopt);
    const auto save_us =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count() /
        kTimedSaves;

    // Each round waits for 0, 1 or 2 finished saves, then kills after up to 1.5 save durations:
    // mostly inside the next save, sometimes between saves.
    std::mt19937 random(20240601);
    std::uniform_int_distribution<std::int64_t> delay_us(0, save_us * 3 / 2 + 50);
    constexpr int kRounds = 60;
    for (int round = 0; round < kRounds; ++round) {
        int done[2];
        ASSERT_EQ(::pipe(done), 0);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            ::close(done[0]);
            save_forever(file, done[1]);
        }
        ::close(done[1]);
        const std::size_t finished = static_cast<std::size_t>(round % 3);
        for (std::size_t i = 0; i < finished; ++i) {
            char saved = 0;
            ASSERT_EQ(::read(done[0], &saved, 1), 1) << "the saving child stopped by itself: a save failed";
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
        ASSERT_EQ(::kill(child, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ::close(done[0]);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the saving child stopped by itself: a save failed";

        const ProgressLoadResult loaded = load_progress(file);
        ASSERT_EQ(loaded.problem, std::nullopt) << "round " << round;
        ASSERT_FALSE(loaded.progress.lessons.empty()) << "round " << round;
        const std::size_t generation = loaded.progress.lessons.begin()->second.step_reached;
        ASSERT_EQ(loaded.progress, snapshot(generation)) << "round " << round << ": not one complete snapshot";
        ASSERT_GE(generation, finished) << "round " << round << ": a finished save was lost";
    }

    // Some kills landed inside saves: those leave their temporary files behind.
    std::size_t leftovers = 0;
    for (const auto& entry : fs::directory_iterator(folder.path()))
        leftovers += entry.path().filename().string().rfind("progress.toml.tmp-", 0) == 0;
    EXPECT_GT(leftovers, 0u);
}
