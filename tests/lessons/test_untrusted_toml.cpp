// TOML that anyone may have written never reaches toml++ (or the readers walking its tables) when
// it could overflow the stack: keys of more than 16 parts and nesting deeper than 16 are refused
// with a message and a place; dots in strings, comments and values do not count. The inputs that
// crashed before are here at the size that crashed.
#include "lessons/lesson_parser.h"
#include "lessons/lesson_shelf.h"
#include "lessons/progress.h"
#include "lessons/toml_input.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

std::string dotted_key(std::size_t parts) {
    std::string key = "a";
    for (std::size_t i = 1; i < parts; ++i) key += ".a";
    return key;
}

constexpr const char* kLessonStart = "title = \"t\"\n[[step]]\ntitle = \"s\"\ntext = \"x\"\n";

std::string parse_error(std::string_view text) {
    const TomlParse parsed = parse_toml(text, "t.toml", kLessonFile);
    EXPECT_FALSE(parsed.table) << text.substr(0, 80);
    return std::to_string(parsed.at.line) + ":" + std::to_string(parsed.at.column) + ": " + parsed.error;
}

bool parses(std::string_view text) {
    const TomlParse parsed = parse_toml(text, "t.toml", kLessonFile);
    EXPECT_TRUE(parsed.table) << parsed.error << "\n" << text.substr(0, 200);
    return parsed.table.has_value();
}

}  // namespace

TEST(UntrustedToml, ADeepDottedKeyInAStepStateIsRefusedNotACrash) {
    // 5,000 parts overflowed the stack under ASan, 50,000 in Release, in step_state_parser.cpp.
    for (std::size_t parts : {5000u, 50000u}) {
        const LessonLoadResult result = parse_lesson(
            std::string(kLessonStart) + "[step.state]\n" + dotted_key(parts) + " = 1\n", "deep.toml");
        ASSERT_EQ(result.errors.size(), 1u);
        EXPECT_EQ(result.errors[0], "deep.toml:6:32: more than 16 parts separated by dots (a key may have at most 16)");
    }
}

TEST(UntrustedToml, ADeepKeyAtTheTopOrInAHeaderIsRefusedNotACrash) {
    EXPECT_EQ(parse_error(dotted_key(40000) + " = 1\n"),
              "1:32: more than 16 parts separated by dots (a key may have at most 16)");
    EXPECT_EQ(parse_error("[" + dotted_key(40000) + "]\n"),
              "1:33: more than 16 parts separated by dots (a key may have at most 16)");
    EXPECT_EQ(parse_error("x = " + std::string(17, '[') + std::string(17, ']') + "\n"),
              "1:21: lists, inline tables or table headers nested more than 16 deep (at most 16 are accepted)");
    EXPECT_EQ(parse_error("x = " + std::string(40000, '{')),
              "1:21: lists, inline tables or table headers nested more than 16 deep (at most 16 are accepted)");
}

TEST(UntrustedToml, SixteenPartsAndSixteenLevelsAreAccepted) {
    EXPECT_TRUE(parses(dotted_key(16) + " = 1\n[" + dotted_key(15) + ".b]\n" + dotted_key(16) + " = 2\n"));
    EXPECT_TRUE(parses("x = " + std::string(16, '[') + std::string(16, ']') + "\n"));
    EXPECT_EQ(parse_error(dotted_key(17) + " = 1\n"),
              "1:32: more than 16 parts separated by dots (a key may have at most 16)");
}

TEST(UntrustedToml, DotsInStringsCommentsAndValuesDoNotCount) {
    const std::string dots(200, '.');
    EXPECT_TRUE(parses("a = \"" + dots + "\"\nb = '" + dots + "'\n# " + dots + "\n"));
    EXPECT_TRUE(
        parses("c = \"\"\"\n" + dots + "\n\\\"\"\" still inside " + dots + "\n\"\"\"\nd = '''\n" + dots + "\n'''\n"));
    EXPECT_TRUE(parses("\"" + dots + "\".\"" + dots + "\" = 1\n"));  // quoted keys: one part each
    std::string floats = "e = [";
    for (int i = 0; i < 100; ++i) floats += "1.5, ";
    EXPECT_TRUE(parses(floats + "2.5]\nf = 1979-05-27T07:32:00.999\ng = { h.i = 0.5, j = 6.626e-34 }\n"));
    EXPECT_TRUE(parses("k = \"\"\"quotes at the end\"\"\"\"\"\n"));
}

TEST(UntrustedToml, ALessonTooLargeIsRefused) {
    const LessonLoadResult result = parse_lesson(std::string(kLessonFile.max_bytes + 1, ' '), "big.toml");
    ASSERT_EQ(result.errors.size(), 1u);
    EXPECT_EQ(result.errors[0],
              "big.toml:1:1: the text is too long: it has more than 1 MiB, the most a lesson file may have");
}

TEST(UntrustedToml, ADeepLessonBesideAGoodOneIsLeftOffTheShelf) {
    // The lesson pane reads every .toml in the folder: one such file crashed the window and render --ui.
    TempFolder folder;
    const auto good = folder.write("01-good.toml", std::string(kLessonStart));
    folder.write("02-deep.toml", std::string(kLessonStart) + "[step.state]\n" + dotted_key(50000) + " = 1\n");
    folder.write("03-top.toml", dotted_key(40000) + " = 1\n");
    const std::vector<ShelfEntry> shelf = lessons_beside(good);
    ASSERT_EQ(shelf.size(), 1u);
    EXPECT_EQ(shelf[0].file, good);
}

TEST(UntrustedToml, ADeepKeyInTheProgressFileIsAProblemNotACrash) {
    const ProgressLoadResult read = read_progress_text("version = 1\n" + dotted_key(40000) + " = 1\n", "progress.toml");
    ASSERT_EQ(read.problems.size(), 1u);
    EXPECT_EQ(
        read.problems[0],
        "progress.toml:2:32: not a progress file: more than 16 parts separated by dots (a key may have at most 16)");
    EXPECT_TRUE(read.file_unusable);
}
