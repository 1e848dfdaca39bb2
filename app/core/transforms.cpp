#include "core/transforms.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace shadelab {

glm::mat4 translation_matrix(const LabState& state) { return glm::translate(glm::mat4(1.0f), state.translate); }

glm::mat4 rotation_matrix(const LabState& state) {
    const glm::vec3 r = glm::radians(state.rotate);
    const glm::mat4 rx = glm::rotate(glm::mat4(1.0f), r.x, {1, 0, 0});
    const glm::mat4 ry = glm::rotate(glm::mat4(1.0f), r.y, {0, 1, 0});
    const glm::mat4 rz = glm::rotate(glm::mat4(1.0f), r.z, {0, 0, 1});
    return rz * ry * rx;
}

glm::mat4 scale_matrix(const LabState& state) { return glm::scale(glm::mat4(1.0f), state.scale); }

glm::mat4 model_matrix(const LabState& state) {
    return translation_matrix(state) * rotation_matrix(state) * scale_matrix(state);
}

glm::mat4 view_matrix(const Camera& camera) { return glm::lookAt(camera.eye, camera.target, camera.up); }

glm::mat4 projection_matrix(const Camera& camera, float aspect) {
    // fov spans the shorter side, so a view taller than wide (large panels) still shows the model.
    float fovy = glm::radians(camera.fov);
    if (aspect < 1.0f) fovy = 2.0f * std::atan(std::tan(0.5f * fovy) / aspect);
    return glm::perspective(fovy, aspect, camera.near, camera.far);
}

glm::mat3 cofactor(const glm::mat3& a) {
    return glm::mat3(glm::cross(a[1], a[2]), glm::cross(a[2], a[0]), glm::cross(a[0], a[1]));
}

bool is_singular(const glm::mat3& a) {
    // Relative to the size of A, so that a tiny but uniform scale is not called singular.
    const float size = glm::length(a[0]) * glm::length(a[1]) * glm::length(a[2]);
    return size == 0.0f || std::abs(glm::determinant(a)) <= kSingularDeterminant * size;
}

NormalMatrix normal_matrix(const glm::mat3& a, NormalTransform transform) {
    switch (transform) {
        case NormalTransform::Model: return {a, false};
        case NormalTransform::Cofactor: return {cofactor(a), false};
        case NormalTransform::InverseTranspose:
            if (is_singular(a)) return {cofactor(a), true};
            return {glm::transpose(glm::inverse(a)), false};
    }
    return {};
}

}  // namespace shadelab
