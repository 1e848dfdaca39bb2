// Reading a test script for `shadelab script` (script_runner.h runs it); the format, and what each
// action does: tests/scripts/README.md. The whole script is read and checked before anything runs,
// lessons and state files included, so a bad script writes nothing; every problem is one line,
// "FILE:LINE: what is wrong (what is accepted)".
#pragma once
#include "cli/script_actions.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct ScriptParseResult {
    std::optional<Script> script;     // set only when errors is empty
    std::vector<std::string> errors;  // in the order of the file
};

// Reads the script file, then the lessons and state files it names.
ScriptParseResult load_script(const std::filesystem::path& file);

// file names the script in messages and is where its relative paths start from.
ScriptParseResult parse_script(std::string_view text, const std::filesystem::path& file);

}  // namespace shadelab
