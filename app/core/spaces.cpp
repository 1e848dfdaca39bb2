#include "core/spaces.h"

#include "core/lighting.h"
#include "core/transforms.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

const char* space_name(Space space) {
    switch (space) {
        case Space::Object: return "object";
        case Space::World: return "world";
        case Space::Eye: return "eye";
        case Space::Clip: return "clip";
        case Space::Tangent: return "tangent";
    }
    return "";
}

glm::vec4 light_in_world(const LabState& state, int index) {
    const Light& light = state.lights.at(std::size_t(index));
    const glm::vec4 p(light.position, light.type == LightType::Point ? 1.0f : 0.0f);
    switch (light.attach) {
        case LightAttach::World: return p;
        case LightAttach::Object: return model_matrix(state) * p;
        case LightAttach::Camera: return glm::inverse(view_matrix(state.camera)) * p;
    }
    return p;
}

int selected_light_index(const LabState& state) {
    return std::clamp(state.selected_light, 1, std::max(1, state.light_count)) - 1;
}

static glm::vec3 divide_by_w(glm::vec4 p) {
    // Points on the eye plane (w = 0) have no image; keep them finite rather than NaN.
    const float w = std::abs(p.w) < 1e-6f ? std::copysign(1e-6f, p.w) : p.w;
    return glm::vec3(p) / w;
}

glm::vec3 to_space(const LightingFrame& frame, glm::vec3 object_point) {
    const glm::vec4 p = frame.point_to_space * glm::vec4(object_point, 1.0f);
    return frame.divide_by_w ? divide_by_w(p) : glm::vec3(p);
}

static std::string singular_warning(const char* what) {
    return std::string("the model matrix M is singular (det M = 0: a scale component is zero), so ") + what;
}

LightingFrame make_lighting_frame(const LabState& state, float aspect) {
    const glm::mat4 model = model_matrix(state);
    const glm::mat4 view = view_matrix(state.camera);
    const glm::mat4 projection = projection_matrix(state.camera, aspect);
    const glm::vec3 look = glm::normalize(state.camera.target - state.camera.eye);
    const bool singular = is_singular(glm::mat3(model));

    LightingFrame f;
    f.space = state.space;
    f.local_viewer = state.viewer == Viewer::Local;
    if (f.space == Space::Object && singular) {
        f.space = Space::World;
        f.warnings.push_back(
            singular_warning("M^-1 does not exist and object space cannot be used: lighting in world space instead"));
    }

    glm::mat4 to_space_matrix(1.0f);
    glm::mat4 light_from_world(1.0f);
    switch (f.space) {
        case Space::Object: {
            const glm::mat4 object_from_world = glm::inverse(model);
            f.eye = object_from_world * glm::vec4(state.camera.eye, 1.0f);
            f.view_dir = safe_normalize(glm::mat3(object_from_world) * -look);
            light_from_world = object_from_world;
            break;
        }
        case Space::World:
            to_space_matrix = model;
            f.eye = state.camera.eye;
            f.view_dir = -look;
            break;
        case Space::Eye:
        case Space::Tangent:  // from eye space, each vertex's T, B, N take l and v on (core/shading.h)
            to_space_matrix = view * model;
            f.eye = glm::vec3(0.0f);
            f.view_dir = glm::vec3(0.0f, 0.0f, 1.0f);
            light_from_world = view;
            break;
        case Space::Clip:
            to_space_matrix = projection * view * model;
            f.divide_by_w = true;
            f.local_viewer = false;  // the eye is at infinity: both viewers give the same v
            f.view_dir = glm::vec3(0.0f, 0.0f, -1.0f);
            light_from_world = projection * view;
            break;
    }
    f.point_to_space = to_space_matrix;
    for (int i = 0; i < std::clamp(state.light_count, 1, kMaxLights); ++i) {
        const glm::vec4 light = light_from_world * light_in_world(state, i);
        const glm::vec4 position = f.divide_by_w ? glm::vec4(divide_by_w(light), 1.0f) : light;
        f.lights.push_back({position, state.lights[std::size_t(i)].color});
    }

    if (f.space != Space::Object) {
        const NormalMatrix n = normal_matrix(glm::mat3(to_space_matrix), state.normal_transform);
        f.normal_to_space = n.matrix;
        if (n.fell_back_to_cofactor)
            f.warnings.push_back(
                singular_warning("M^-T does not exist: normals are transformed by the cofactor matrix cof(M) instead"));
    }
    return f;
}

}  // namespace shadelab
