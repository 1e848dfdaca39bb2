// The matrices of the lab: model M = T R S, view V, projection P, and the three ways of
// transforming normals (inverse-transpose, the model matrix itself, the cofactor matrix).
#pragma once
#include "core/lab_state.h"

namespace shadelab {

glm::mat4 translation_matrix(const LabState& state);  // T
glm::mat4 rotation_matrix(const LabState& state);     // R = Rz Ry Rx (x applied first)
glm::mat4 scale_matrix(const LabState& state);        // S
glm::mat4 model_matrix(const LabState& state);        // M = T R S
glm::mat4 view_matrix(const Camera& camera);          // V, right-handed, looking down -z
// P, OpenGL clip conventions; camera.fov spans the view's shorter side (vertical when landscape).
glm::mat4 projection_matrix(const Camera& camera, float aspect);

// cof(A) = det(A) A^-T, built from cross products of A's columns: defined for any A.
glm::mat3 cofactor(const glm::mat3& a);

// |det A| below this counts as singular (M^-1 does not exist).
constexpr float kSingularDeterminant = 1e-8f;
bool is_singular(const glm::mat3& a);

struct NormalMatrix {
    glm::mat3 matrix{1.0f};
    bool fell_back_to_cofactor = false;  // inverse-transpose asked for, but A is singular
};

// The matrix that maps normals when points are mapped by A.
//   InverseTranspose: A^-T (correct); for a singular A it does not exist, and the cofactor
//                     matrix (same direction wherever A^-T exists with det A > 0) is used instead.
//   Model:            A itself (wrong unless A is a similarity).
//   Cofactor:         cof(A) = det(A) A^-T (right direction, flipped when det A < 0).
NormalMatrix normal_matrix(const glm::mat3& a, NormalTransform transform);

}  // namespace shadelab
