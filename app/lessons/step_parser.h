// Reads one [[step]] table: its text fields, highlight (parameter names), code.highlight (code
// tags, core/code_tags.h), pick (three finite
// numbers), state (step_state_parser.h) and check (check_parser.h), and checks the step's state
// as a whole with core's validate().
#pragma once
#include "lessons/lesson.h"
#include "lessons/toml_fields.h"

#include <cstddef>
#include <filesystem>

namespace shadelab {

// step_number counts from 1. Every problem is reported; the step returned is then incomplete.
Step parse_step(const toml::table& table, std::size_t step_number, const std::filesystem::path& lesson_file,
                ErrorList& errors);

}  // namespace shadelab
