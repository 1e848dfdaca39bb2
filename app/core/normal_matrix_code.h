// The C++ behind the normal matrix, as the code pane shows it: one line that builds N for a space
// and a normal transform, e.g. `glm::mat3 N = glm::transpose(glm::inverse(glm::mat3(V * M)));`.
// It is make_lighting_frame (core/spaces.cpp), which takes A = the upper 3x3 of the space's point
// matrix, with normal_matrix (core/transforms.cpp) written out. The table of point matrices sits
// here beside them; tests/core/test_normal_matrix_code.cpp evaluates every line shown and compares
// it with the frame's normal_to_space, so a line that is not the one that runs fails.
#pragma once
#include "core/lab_state.h"

#include <optional>
#include <string>

namespace shadelab {

// space: the one actually used (LightingFrame::space); fell_back_to_cofactor: M^-T was asked for
// but A is singular. Nothing for a space this table does not know.
std::optional<std::string> normal_matrix_code(Space space, NormalTransform transform, bool fell_back_to_cofactor);

// The point matrix of a space in the names M, V, P ("V * M"); nothing in object space, whose
// normals stay as they are, or for a space the table does not know.
std::optional<std::string> point_matrix_code(Space space);

}  // namespace shadelab
