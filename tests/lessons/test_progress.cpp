// Per-user progress: where it lives, round trips, atomic replacement (a leftover temporary file
// from a crash never hides the old progress, and the next load or save removes it), and corrupt or
// unreadable files reported and ignored.
#include "core/atomic_file.h"
#include "lessons/progress.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

Progress sample_progress() {
    Progress p;
    p.lessons["/home/ann/lessons/blinn_phong.toml"] = {2, {0, 2}};
    p.lessons["/home/ann/lessons/\"quoted\" \\ and ünïcode.toml"] = {0, {}};
    return p;
}

std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The id of a process that has ended: forked, exited and reaped.
pid_t ended_process() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

// The name write_file_atomically gives its temporary file for progress.toml in process writer.
std::string temporary_of(pid_t writer) { return "progress.toml.tmp-" + std::to_string(writer) + "-Ab12Cd"; }

const std::string kHalfSaved = "version = 1\n[[lesson]]\npath = \"/x.toml\"\nstep_rea";

}  // namespace

TEST(ProgressFile, FollowsTheXdgDataHome) {
    EXPECT_EQ(progress_file("/data", "/home/ann"), fs::path("/data/shadelab/progress.toml"));
    EXPECT_EQ(progress_file("", "/home/ann"), fs::path("/home/ann/.local/share/shadelab/progress.toml"));
    EXPECT_EQ(progress_file("relative/data", "/home/ann"), fs::path("/home/ann/.local/share/shadelab/progress.toml"));
    EXPECT_EQ(progress_file("", ""), std::nullopt);

    const char* xdg = std::getenv("XDG_DATA_HOME");
    const std::string saved = xdg ? xdg : "";
    ::setenv("XDG_DATA_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(default_progress_file(), fs::path("/tmp/xdg-test/shadelab/progress.toml"));
    if (xdg) ::setenv("XDG_DATA_HOME", saved.c_str(), 1);
    else ::unsetenv("XDG_DATA_HOME");
}

TEST(ProgressFile, LessonsAreKeyedByTheirCanonicalPath) {
    TempFolder folder;
    const fs::path lesson = folder.write("lessons/a.toml", "");
    fs::create_directory_symlink(folder.path() / "lessons", folder.path() / "link");
    const std::string key = lesson_key(lesson);
    EXPECT_EQ(key, fs::canonical(lesson).string());
    EXPECT_EQ(lesson_key(folder.path() / "lessons" / "." / "a.toml"), key);
    EXPECT_EQ(lesson_key(folder.path() / "link" / "a.toml"), key);
    EXPECT_TRUE(fs::path(lesson_key("relative/lesson.toml")).is_absolute());
}

TEST(Progress, RoundTrips) {
    TempFolder folder;
    const fs::path file = folder.path() / "data" / "shadelab" / "progress.toml";  // folders are created
    const Progress progress = sample_progress();
    ASSERT_EQ(save_progress(progress, file), std::nullopt);
    const ProgressLoadResult loaded = load_progress(file);
    EXPECT_EQ(loaded.problems, std::vector<std::string>{});
    EXPECT_EQ(loaded.progress, progress);
    EXPECT_EQ(file_names_in(file.parent_path()), std::vector<std::string>{"progress.toml"});  // no temporary left

    ASSERT_EQ(save_progress(Progress{}, file), std::nullopt);
    EXPECT_EQ(load_progress(file).progress, Progress{});
}

TEST(Progress, MissingFileIsEmptyProgressWithoutAProblem) {
    TempFolder folder;
    const ProgressLoadResult loaded = load_progress(folder.path() / "progress.toml");
    EXPECT_EQ(loaded.problems, std::vector<std::string>{});
    EXPECT_EQ(loaded.progress, Progress{});
}

TEST(Progress, ALeftoverTemporaryFromACrashLeavesTheOldProgressAndTheNextLoadRemovesIt) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    const Progress old = sample_progress();
    ASSERT_EQ(save_progress(old, file), std::nullopt);
    // A save killed half-way: its temporary file holds half of the new contents.
    folder.write(temporary_of(ended_process()), kHalfSaved);
    const ProgressLoadResult loaded = load_progress(file);
    EXPECT_EQ(loaded.problems, std::vector<std::string>{});
    EXPECT_EQ(loaded.progress, old);
    EXPECT_EQ(file_names_in(folder.path()), std::vector<std::string>{"progress.toml"});
    // The next save goes through.
    Progress newer = old;
    newer.lessons["/x.toml"] = {5, {1}};
    ASSERT_EQ(save_progress(newer, file), std::nullopt);
    EXPECT_EQ(load_progress(file).progress, newer);
}

TEST(Progress, TheNextSaveRemovesALeftoverTemporary) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    folder.write(temporary_of(ended_process()), kHalfSaved);
    ASSERT_EQ(save_progress(sample_progress(), file), std::nullopt);
    EXPECT_EQ(file_names_in(folder.path()), std::vector<std::string>{"progress.toml"});
}

TEST(Progress, ALiveWritersTemporaryAndOtherFilesAreLeftAlone) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    const pid_t ended = ended_process();
    std::vector<std::string> kept = {
        temporary_of(::getppid()),   // a live writer (the test runner) may be saving right now
        temporary_of(::getpid()),    // so may another thread of this process
        "progress.toml.tmp-Ab12Cd",  // not named by a writer's process id
        "progress.toml.tmp-" + std::to_string(ended) + "-Ab12Cd7",
        "progress.toml.tmp--" + std::to_string(ended) + "-Ab12Cd",
        "other.toml.tmp-" + std::to_string(ended) + "-Ab12Cd",  // another file's
    };
    for (const std::string& name : kept) folder.write(name, kHalfSaved);
    ASSERT_EQ(load_progress(file).problems, std::vector<std::string>{});
    ASSERT_EQ(save_progress(sample_progress(), file), std::nullopt);
    ASSERT_EQ(load_progress(file).progress, sample_progress());
    kept.push_back("progress.toml");
    std::sort(kept.begin(), kept.end());
    EXPECT_EQ(file_names_in(folder.path()), kept);
}

TEST(Progress, SavingReplacesTheFileInsteadOfRewritingIt) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    ASSERT_EQ(save_progress(sample_progress(), file), std::nullopt);
    const std::string old_text = read(file);
    std::ifstream old_reader(file, std::ios::binary);  // a reader that opened the old file
    ASSERT_EQ(save_progress(Progress{}, file), std::nullopt);
    std::ostringstream seen;
    seen << old_reader.rdbuf();
    EXPECT_EQ(seen.str(), old_text);  // still the complete old file: it was renamed over, not truncated
    EXPECT_NE(read(file), old_text);
}

TEST(Progress, AFailedSaveReportsAndLeavesNoTemporary) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    fs::create_directories(file / "in_the_way");  // a folder where the file should go
    const auto problem = save_progress(sample_progress(), file);
    ASSERT_TRUE(problem);
    EXPECT_EQ(*problem,
              file.string() +
                  ": cannot write: it is a directory, not a regular file (ShadeLab only writes regular files, "
                  "replacing them whole)");
    EXPECT_EQ(file_names_in(folder.path()), std::vector<std::string>{"progress.toml"});
}

// The names in folder that start with "progress.toml.bad-" (the copies kept of files with a problem).
std::vector<std::string> backups_in(const fs::path& folder) {
    std::vector<std::string> names;
    for (const std::string& name : file_names_in(folder))
        if (name.rfind("progress.toml.bad-", 0) == 0) names.push_back(name);
    return names;
}

TEST(Progress, OneBadEntryIsDroppedAndEveryOtherKept) {
    // One bad [[lesson]] (step_reached = -1) used to make the next window discard the whole file.
    TempFolder folder;
    const std::string text = "version = 1\n"
                             "[[lesson]]\npath = \"/a.toml\"\nstep_reached = -1\n"
                             "[[lesson]]\npath = \"/b.toml\"\nstep_reached = 3\npassed_checks = [0, 2]\n"
                             "[[lesson]]\npath = \"/c.toml\"\nstep_reached = 1\npassed_checks = [1, \"x\"]\n"
                             "[[lesson]]\npath = \"/b.toml\"\nstep_reached = 4\n";
    const fs::path file = folder.write("progress.toml", text);
    const ProgressLoadResult loaded = load_progress(file);
    Progress kept;
    kept.lessons["/b.toml"] = {3, {0, 2}};
    EXPECT_EQ(loaded.progress, kept);
    const std::string name = file.string();
    EXPECT_EQ(loaded.problems, (std::vector<std::string>{
                                   name + ":2:1: step_reached is not an index (an integer >= 0) (entry dropped)",
                                   name + ":12:21: passed_checks holds something other than an index (entry dropped)",
                                   name + ":13:1: a second [[lesson]] for '/b.toml' (entry dropped)"}));
    EXPECT_FALSE(loaded.file_unusable);
    ASSERT_TRUE(loaded.backup);
    EXPECT_EQ(backups_in(folder.path()), std::vector<std::string>{loaded.backup->filename().string()});
    EXPECT_EQ(read(*loaded.backup), text) << "the file as it was";
    EXPECT_TRUE(loaded.may_save);
    EXPECT_EQ(loaded.notice, "3 of the lessons in your saved progress were dropped (" + loaded.problems[0] +
                                 "; ...); the other 1 are kept. The file as it was is kept as " +
                                 loaded.backup->string() + ".");
}

TEST(Progress, AFileThatIsNotProgressIsKeptAsideAndProgressStartsAfresh) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    const std::string name = file.string();
    const auto problem_with = [&](std::string_view text) {
        fs::remove_all(folder.path());
        fs::create_directories(folder.path());
        folder.write("progress.toml", text);
        const ProgressLoadResult loaded = load_progress(file);
        EXPECT_EQ(loaded.progress, Progress{}) << text;
        EXPECT_TRUE(loaded.file_unusable) << text;
        EXPECT_EQ(backups_in(folder.path()).size(), 1u) << text;
        EXPECT_EQ(loaded.problems.size(), 1u) << text;
        EXPECT_NE(loaded.notice.value_or("").find("Your saved progress could not be used ("), std::string::npos);
        return loaded.problems.empty() ? "no problem reported" : loaded.problems[0];
    };
    EXPECT_EQ(problem_with("version = 7\n"), name + ":1:11: expected version = 1");
    EXPECT_EQ(problem_with("[[lesson]]\n"), name + ":1:1: expected version = 1");
    EXPECT_EQ(problem_with("version = 1\nlesson = 3\n"), name + ":2:10: lesson is not a list of [[lesson]] tables");
    for (std::string_view garbage : {std::string_view("version = = 1\n"), std::string_view("\xff\xfe\x00\x01", 4),
                                     std::string_view("version = 1\n[[lesson]]\npath = \"/a.toml\"\nstep_rea")}) {
        const std::string problem = problem_with(garbage);
        EXPECT_EQ(problem.rfind(name + ":", 0), 0u) << problem;
        EXPECT_NE(problem.find(": not a progress file: TOML syntax error: "), std::string::npos) << problem;
        EXPECT_EQ(problem.find('\n'), std::string::npos) << problem;
    }
}

TEST(Progress, AFileThatCannotBeReadIsMovedAside) {
    TempFolder folder;
    const fs::path file = folder.write("progress.toml", "");
    ASSERT_EQ(::truncate(file.c_str(), off_t(2 * 1024 * 1024)), 0);  // more than a progress file may have
    const ProgressLoadResult loaded = load_progress(file);
    EXPECT_EQ(loaded.progress, Progress{});
    EXPECT_EQ(loaded.problems,
              std::vector<std::string>{file.string() +
                                       ": cannot read: it has more than 1 MiB, the most a progress file may have"});
    ASSERT_TRUE(loaded.backup);
    EXPECT_FALSE(fs::exists(file));
    EXPECT_EQ(fs::file_size(*loaded.backup), 2u * 1024 * 1024);
    EXPECT_TRUE(loaded.may_save);
}

TEST(Progress, WithoutACopyNothingIsSaved) {
    TempFolder folder;
    const fs::path file = folder.path() / "progress.toml";
    fs::create_directory(file);
    const ProgressLoadResult loaded = load_progress(file);
    EXPECT_EQ(loaded.progress, Progress{});
    EXPECT_EQ(loaded.problems,
              std::vector<std::string>{file.string() + ": cannot open: it is a directory, not a progress file"});
    EXPECT_FALSE(loaded.backup);
    EXPECT_FALSE(loaded.may_save);
    EXPECT_EQ(loaded.notice, "Your saved progress could not be used (" + loaded.problems[0] +
                                 "), so it starts afresh. No copy of the file could be kept (it is not a regular "
                                 "file), so nothing is saved in this session, to lose nothing more.");
}

TEST(Progress, ItsTextReadsBackExactly) {
    const ProgressLoadResult read = read_progress_text(progress_text(sample_progress()), "p.toml");
    EXPECT_EQ(read.problems, std::vector<std::string>{});
    EXPECT_EQ(read.progress, sample_progress());
}
