// Reading lesson files (the format: lessons/FORMAT.md). Everything is validated and every problem
// is collected, each as "FILE:LINE:COLUMN: what is wrong (what is accepted)": TOML syntax, unknown
// or missing fields (typos included), state keys and values (through core's parameter table),
// highlight names, picks, checks, and OBJ paths (which must exist inside the lesson's folder).
#pragma once
#include "lessons/lesson.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct LessonLoadResult {
    std::optional<Lesson> lesson;     // set only when errors is empty
    std::vector<std::string> errors;  // in the order of the file; "FILE: cannot open: reason" for the file itself
};

LessonLoadResult load_lesson(const std::filesystem::path& file);

// file names the lesson in messages and is where its OBJ paths start from (its folder);
// it is stored as Lesson::source.
LessonLoadResult parse_lesson(std::string_view text, const std::filesystem::path& file);

}  // namespace shadelab
