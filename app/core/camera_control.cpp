#include "core/camera_control.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

Camera orbit(const Camera& camera, float yaw_degrees, float pitch_degrees) {
    const glm::vec3 offset = camera.eye - camera.target;
    const float distance = glm::length(offset);
    float yaw = std::atan2(offset.x, offset.z);
    float pitch = std::asin(std::clamp(offset.y / distance, -1.0f, 1.0f));
    yaw += glm::radians(yaw_degrees);
    pitch = std::clamp(pitch + glm::radians(pitch_degrees), glm::radians(-85.0f), glm::radians(85.0f));
    Camera moved = camera;
    moved.eye = camera.target +
                distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    moved.up = {0.0f, 1.0f, 0.0f};
    return moved;
}

Camera observer_camera(const Camera& eye, float aspect) {
    Camera observer = orbit(eye, 75.0f, 20.0f);
    const glm::vec3 look_at = eye.target + 0.45f * (eye.eye - eye.target);
    // The scene (the eye beside the model) is wide: framed for 4:3. The field of view spans the
    // shorter side (projection_matrix), so a narrower view sees max(aspect, 1) times its height across.
    const float back = std::max(1.0f, (4.0f / 3.0f) / std::max(aspect, 1.0f));
    observer.eye = look_at + 1.5f * back * (observer.eye - eye.target);
    observer.target = look_at;
    observer.far = std::max(eye.far, 4.0f * glm::length(observer.eye - look_at));
    return observer;
}

Camera viewing_camera(const LabState& state, float aspect) {
    return state.show.observer ? observer_camera(state.camera, aspect) : state.camera;
}

Camera pan(const Camera& camera, float dx, float dy) {
    const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float view_height = 2.0f * glm::length(camera.target - camera.eye) *
                              std::tan(glm::radians(camera.fov) / 2.0f);
    const glm::vec3 shift = view_height * (dx * right + dy * up);
    Camera moved = camera;
    moved.eye += shift;
    moved.target += shift;
    return moved;
}

Camera zoom(const Camera& camera, float factor) {
    const glm::vec3 offset = camera.eye - camera.target;
    const float distance = std::clamp(glm::length(offset) * factor, 0.2f, 50.0f);
    Camera moved = camera;
    moved.eye = camera.target + distance * glm::normalize(offset);
    return moved;
}

}  // namespace shadelab
