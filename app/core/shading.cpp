#include "core/shading.h"

#include "core/normal_map.h"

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

static glm::vec2 texcoord_at(const Mesh& mesh, glm::uvec3 corners, glm::vec3 b) {
    return b.x * mesh.texcoords[corners.x] + b.y * mesh.texcoords[corners.y] + b.z * mesh.texcoords[corners.z];
}

// The lights at a point with unit n and v, light i from the direction l_of(i).
template <class LightDirection>
static SurfaceSample light_with(const LightingInputs& in, const LightingFrame& frame, glm::vec3 position, glm::vec3 n,
                                glm::vec3 v, LightDirection l_of) {
    SurfaceSample s;
    s.position = position;
    s.n = n;
    s.v = v;
    glm::vec3 sum(0.0f);
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
        const glm::vec3 l = l_of(i);
        s.lights.push_back({l, evaluate_lighting(in, frame.lights[i].color, s.n, l, s.v)});
        sum += s.lights.back().terms.sum();
    }
    s.lit_color = s.color = clamp_color(sum);
    return s;
}

static SurfaceSample light_at(const LightingInputs& in, const LightingFrame& frame, glm::vec3 position,
                              glm::vec3 normal, bool renormalize = true) {
    return light_with(in, frame, position, renormalize ? safe_normalize(normal) : normal, view_vector(frame, position),
                      [&](std::size_t i) { return light_vector(frame.lights[i], position); });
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
    const NormalMapping mapping = normal_mapping(state, mesh.has_tangent_frame());
    const glm::vec3 position = interpolate(position_at);
    if (mapping.tangent_space) {
        // Per vertex, as surface.vert: the frame T, B, N in eye space, and l, v moved into it.
        std::vector<glm::vec3> light_at_corner(frame.lights.size() * 3);
        glm::vec3 view_at[3];
        for (int i = 0; i < 3; ++i) {
            const glm::mat3 to_tangent = glm::transpose(eye_tangent_frame(frame, mesh, corners[i]));
            for (std::size_t j = 0; j < frame.lights.size(); ++j)
                light_at_corner[j * 3 + std::size_t(i)] = to_tangent * light_vector(frame.lights[j], position_at[i]);
            view_at[i] = to_tangent * view_vector(frame, position_at[i]);
        }
        const glm::vec3 n = mapping.map
                                ? mapped_normal(*mapping.map, state.normal_map, texcoord_at(mesh, corners, barycentric))
                                : glm::vec3(0.0f, 0.0f, 1.0f);
        return light_with(in, frame, position, n, safe_normalize(interpolate(view_at)), [&](std::size_t j) {
            const glm::vec3* l = &light_at_corner[j * 3];
            return safe_normalize(barycentric.x * l[0] + barycentric.y * l[1] + barycentric.z * l[2]);
        });
    }
    // The classic mistake uses the normal as it comes: scaled by the normal matrix (by s, or 1/s,
    // under a uniform scale s) and shortened by the interpolation between the vertices.
    glm::vec3 normal = interpolate(normal_at);
    if (mapping.map) {
        // The mapped normal is a normal of the object, T m.x + B m.y + N m.z, and goes into the space
        // as normals do: T and B by the normal matrix too, interpolated as surface.vert hands them on.
        const glm::vec3 m = mapped_normal(*mapping.map, state.normal_map, texcoord_at(mesh, corners, barycentric));
        glm::vec3 tangent_at[3], bitangent_at[3];
        for (int i = 0; i < 3; ++i) {
            tangent_at[i] = frame.normal_to_space * glm::vec3(mesh.tangents[corners[i]]);
            bitangent_at[i] = frame.normal_to_space * mesh.bitangent(corners[i]);
        }
        normal = mapping.without_tbn ? m
                                     : interpolate(tangent_at) * m.x + interpolate(bitangent_at) * m.y + normal * m.z;
    }
    return light_at(in, frame, position, normal, !state.mistake.no_renormalize);
}

glm::mat3 eye_tangent_frame(const LightingFrame& frame, const Mesh& mesh, std::size_t vertex) {
    const glm::vec3 n = safe_normalize(frame.normal_to_space * mesh.normals[vertex]);
    const glm::vec3 t = glm::mat3(frame.point_to_space) * glm::vec3(mesh.tangents[vertex]);
    const glm::vec3 tangent = safe_normalize(t - glm::dot(t, n) * n);
    return glm::mat3(tangent, mesh.tangents[vertex].w * glm::cross(n, tangent), n);
}

}  // namespace shadelab
