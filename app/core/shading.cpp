#include "core/shading.h"

namespace shadelab {

glm::vec3 surface_point(const Mesh& mesh, std::size_t triangle, glm::vec3 b) {
    const glm::uvec3 t = mesh.triangles[triangle];
    return b.x * mesh.positions[t.x] + b.y * mesh.positions[t.y] + b.z * mesh.positions[t.z];
}

// L - w p: L - p towards a point light (w = 1), L itself for a directional one (w = 0).
glm::vec3 light_vector(const FrameLight& light, glm::vec3 position) {
    return safe_normalize(glm::vec3(light.position) - light.position.w * position);
}

glm::vec3 view_vector(const LightingFrame& frame, glm::vec3 position) {
    return frame.local_viewer ? safe_normalize(frame.eye - position) : frame.view_dir;
}

static SurfaceSample light_at(const LightingInputs& in, const LightingFrame& frame, glm::vec3 position,
                              glm::vec3 normal, bool renormalize = true) {
    SurfaceSample s;
    s.position = position;
    s.n = renormalize ? safe_normalize(normal) : normal;
    s.v = view_vector(frame, position);
    glm::vec3 sum(0.0f);
    for (const FrameLight& light : frame.lights) {
        const glm::vec3 l = light_vector(light, position);
        s.lights.push_back({l, evaluate_lighting(in, light.color, s.n, l, s.v)});
        sum += s.lights.back().terms.sum();
    }
    s.lit_color = s.color = clamp_color(sum);
    return s;
}

SurfaceSample shade_surface(const LabState& state, const LightingFrame& frame, const Mesh& mesh, std::size_t triangle,
                            glm::vec3 barycentric) {
    const LightingInputs in = lighting_inputs(state);
    const glm::uvec3 corners = mesh.triangles[triangle];
    glm::vec3 position_at[3], normal_at[3];
    for (int i = 0; i < 3; ++i) {
        position_at[i] = to_space(frame, mesh.positions[corners[i]]);
        normal_at[i] = frame.normal_to_space * mesh.normals[corners[i]];  // not normalised: interpolated as is
    }
    const auto interpolate = [&](const glm::vec3(&values)[3]) {
        return barycentric.x * values[0] + barycentric.y * values[1] + barycentric.z * values[2];
    };

    switch (state.shading) {
        case Shading::Flat: {
            // As the vertex shader does it: the object-space centroid, taken into the space.
            const glm::vec3 centroid = surface_point(mesh, triangle, glm::vec3(1.0f / 3.0f));
            return light_at(in, frame, to_space(frame, centroid), frame.normal_to_space * mesh.face_normal(triangle));
        }
        case Shading::Gouraud: {
            glm::vec3 color_at[3];
            for (int i = 0; i < 3; ++i) color_at[i] = light_at(in, frame, position_at[i], normal_at[i]).color;
            SurfaceSample s = light_at(in, frame, interpolate(position_at), interpolate(normal_at));
            s.color = interpolate(color_at);
            return s;
        }
        case Shading::Phong: break;
    }
    // The classic mistake uses the normal as it comes: scaled by the normal matrix (by s, or 1/s,
    // under a uniform scale s) and shortened by the interpolation between the vertices.
    return light_at(in, frame, interpolate(position_at), interpolate(normal_at), !state.mistake.no_renormalize);
}

}  // namespace shadelab
