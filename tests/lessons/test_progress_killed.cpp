// Progress survives a killed process. A child saves progress over and over and is killed with
// SIGKILL, many times, at moments spread over a save (before, inside, between saves). Wherever the
// kill lands: the file holds one complete snapshot, at least as new as the last save the child
// reported finished; and the next start, whether it loads or saves first, leaves no temporary
// file of the dead writer behind.
#include "lessons/progress.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <iostream>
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

TEST(ProgressKilled, AKilledSaveLeavesCompleteProgressAndTheNextStartNoTemporary) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    const fs::path copy = folder.path() / "copy" / "progress.toml";
    fs::create_directory(copy.parent_path());
    // The duration of one save only spreads the kills over it; no assertion depends on it.
    constexpr int kTimedSaves = 3;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kTimedSaves; ++i) ASSERT_EQ(save_progress(snapshot(0), file), std::nullopt);
    const auto save_us =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count() /
        kTimedSaves;

    std::mt19937 random(20240601);
    std::uniform_int_distribution<std::int64_t> delay_us(0, save_us * 3 / 2 + 50);
    constexpr int kRounds = 60;
    int inside_a_save = 0;  // kills that left a temporary file: told, not asserted (it depends on timing)
    for (int round = 0; round < kRounds; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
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

        // What the kill left, read from a copy so that reading it cleans up nothing here.
        fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
        const ProgressLoadResult left = load_progress(copy);
        ASSERT_EQ(left.problems, std::vector<std::string>{});
        ASSERT_FALSE(left.progress.lessons.empty());
        const std::size_t generation = left.progress.lessons.begin()->second.step_reached;
        ASSERT_EQ(left.progress, snapshot(generation)) << "not one complete snapshot";
        ASSERT_GE(generation, finished) << "a finished save was lost";

        inside_a_save += file_names_in(folder.path()).size() > 2;

        // The next start: a load in even rounds, a save in odd ones.
        if (round % 2 == 0) {
            const ProgressLoadResult loaded = load_progress(file);
            ASSERT_EQ(loaded.problems, std::vector<std::string>{});
            ASSERT_EQ(loaded.progress, left.progress);
        } else {
            ASSERT_EQ(save_progress(snapshot(generation), file), std::nullopt);
        }
        ASSERT_EQ(file_names_in(folder.path()), (std::vector<std::string>{"copy", "progress.toml"}))
            << "a temporary file of the killed save is left";
    }
    std::cout << inside_a_save << " of " << kRounds << " kills landed inside a save\n";
}
