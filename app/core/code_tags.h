// The tagged lines of the shaders: a line of shaders/*.glsl|vert|frag that ends in `//@NAME`
// (nothing but spaces after it) carries the tag FILE:NAME. The code pane (ui/code_pane.h) highlights the lines of the branch the state
// takes, and a lesson step names tags in `code.highlight` (lessons/FORMAT.md). This table is the
// one list of them; tests/render/test_code_listing.cpp checks that it and the shaders' markers agree.
#pragma once
#include "core/lab_state.h"
#include "core/spaces.h"

#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct CodeTag {
    std::string name;     // "lighting.glsl:phong"
    std::string meaning;  // one line, for messages and the pane's tooltip
    // For a branch: whether the state takes it (frame: the state's make_lighting_frame). A tag
    // without one marks lines that always run.
    bool (*taken)(const LabState& state, const LightingFrame& frame) = nullptr;
};

const std::vector<CodeTag>& code_tags();
const CodeTag* find_code_tag(std::string_view name);
std::vector<std::string> code_tag_names();  // in table order

// The marker that tags a line of GLSL: "//@".
constexpr std::string_view kCodeTagMarker = "//@";

}  // namespace shadelab
