#include "core/normal_matrix_code.h"

#include <array>
#include <utility>

namespace shadelab {

namespace {

// The to_space_matrix of each case in make_lighting_frame; object space keeps N the identity.
// Tangent space starts from eye space's: each vertex's T, B, N then take l and v on (core/shading.h).
constexpr std::array<std::pair<Space, const char*>, 4> kPointMatrices{{
    {Space::World, "M"},
    {Space::Eye, "V * M"},
    {Space::Tangent, "V * M"},
    {Space::Clip, "P * V * M"},
}};

}  // namespace

std::optional<std::string> point_matrix_code(Space space) {
    for (const auto& [s, code] : kPointMatrices)
        if (s == space) return code;
    return std::nullopt;
}

std::optional<std::string> normal_matrix_code(Space space, NormalTransform transform, bool fell_back_to_cofactor) {
    if (space == Space::Object) return "glm::mat3 N = glm::mat3(1.0f);";
    const auto point = point_matrix_code(space);
    if (!point) return std::nullopt;
    const std::string a = "glm::mat3(" + *point + ")";
    std::string n;
    switch (transform) {
        case NormalTransform::InverseTranspose:
            n = fell_back_to_cofactor ? "cofactor(" + a + ")" : "glm::transpose(glm::inverse(" + a + "))";
            break;
        case NormalTransform::Model: n = a; break;
        case NormalTransform::Cofactor: n = "cofactor(" + a + ")"; break;
    }
    return "glm::mat3 N = " + n + ";";
}

}  // namespace shadelab
