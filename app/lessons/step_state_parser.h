// Reads a step's [step.state] table: the same keys as --set, written as TOML dotted keys
// (camera.eye = ...), quoted keys ("camera.eye" = ...) or sub-tables ([step.state.camera]), with
// string, number, boolean or list-of-number values. Each becomes a "key=value" assignment in the
// order of the file, checked through core's apply_assignment; a mesh that is not a built-in shape
// must be an .obj file inside the lesson's folder (lesson_paths.h).
#pragma once
#include "core/lab_state.h"
#include "lessons/lesson.h"
#include "lessons/toml_fields.h"

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab {

// step_name: "step 2". Every accepted assignment is also applied to scratch, so the caller can
// check the state as a whole; every rejected one is reported.
std::vector<Assignment> parse_step_state(const toml::table& table, const std::string& step_name,
                                         const std::filesystem::path& lesson_file, LabState& scratch,
                                         ErrorList& errors);

}  // namespace shadelab
