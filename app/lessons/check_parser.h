// Reads a step's [step.check] table: a task with [[step.check.require]] conditions on state and
// readout keys (check_keys.h), or a multiple-choice question with [[step.check.answer]] tables;
// and its [[step.claim]] tables, conditions of the same form.
#pragma once
#include "lessons/lesson.h"
#include "lessons/toml_fields.h"

#include <cstddef>
#include <optional>

namespace shadelab {

// step_number counts from 1. nullopt when anything is wrong (every problem is reported).
std::optional<Check> parse_check(const toml::table& table, std::size_t step_number, ErrorList& errors);

// A step's [[step.claim]] tables: the same fields as [[step.check.require]]. Only the claims without
// a problem are returned (every problem is reported).
std::vector<Claim> parse_claims(const toml::node& node, std::size_t step_number, ErrorList& errors);

}  // namespace shadelab
