#include "core/picking.h"

#include "core/camera_control.h"
#include "core/compare.h"
#include "core/transforms.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadelab {

static float aspect_of(glm::ivec2 size) { return float(size.x) / float(size.y); }

Ray pixel_ray(const Camera& camera, glm::ivec2 image_size, glm::vec2 pixel) {
    const glm::vec2 ndc{(pixel.x + 0.5f) / float(image_size.x) * 2.0f - 1.0f,
                        1.0f - (pixel.y + 0.5f) / float(image_size.y) * 2.0f};
    const glm::mat4 world_from_clip = glm::inverse(projection_matrix(camera, aspect_of(image_size)) *
                                                   view_matrix(camera));
    const glm::vec4 far = world_from_clip * glm::vec4(ndc, 1.0f, 1.0f);
    return Ray{camera.eye, glm::normalize(glm::vec3(far) / far.w - camera.eye)};
}

// Moller-Trumbore, both sides; returns (distance, u, v) with barycentrics (1-u-v, u, v).
static std::optional<glm::vec3> intersect(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 ab = b - a, ac = c - a;
    const glm::vec3 p = glm::cross(ray.direction, ac);
    const float det = glm::dot(ab, p);
    if (std::abs(det) < 1e-12f) return std::nullopt;  // parallel or degenerate (e.g. zero scale)
    const glm::vec3 s = ray.origin - a;
    const float u = glm::dot(s, p) / det;
    if (u < 0.0f || u > 1.0f) return std::nullopt;
    const glm::vec3 q = glm::cross(s, ab);
    const float v = glm::dot(ray.direction, q) / det;
    if (v < 0.0f || u + v > 1.0f) return std::nullopt;
    const float t = glm::dot(ac, q) / det;
    if (t <= 0.0f) return std::nullopt;
    return glm::vec3(t, u, v);
}

std::optional<PickHit> pick(const Mesh& mesh, const glm::mat4& model, const Ray& ray) {
    std::vector<glm::vec3> world(mesh.positions.size());
    for (std::size_t i = 0; i < world.size(); ++i) world[i] = model * glm::vec4(mesh.positions[i], 1.0f);

    std::optional<PickHit> best;
    float nearest = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        const auto hit = intersect(ray, world[t.x], world[t.y], world[t.z]);
        if (!hit || hit->x >= nearest) continue;
        nearest = hit->x;
        best = PickHit{i, {1.0f - hit->y - hit->z, hit->y, hit->z}, hit->x, {}, ray.origin + hit->x * ray.direction};
    }
    if (best) best->object_position = surface_point(mesh, best->triangle, best->barycentric);
    return best;
}

// Barycentrics of the point of triangle abc closest to p (Ericson, Real-Time Collision Detection 5.1.5).
static glm::vec3 closest_on_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const float v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const float w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const float denominator = va + vb + vc;
    if (denominator == 0.0f) return {1, 0, 0};  // degenerate triangle
    const float v = vb / denominator, w = vc / denominator;
    return {1 - v - w, v, w};
}

std::optional<PickHit> closest_surface_point(const Mesh& mesh, glm::vec3 object_point) {
    std::optional<PickHit> best;
    float nearest = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        const glm::vec3 b = closest_on_triangle(object_point, mesh.positions[t.x], mesh.positions[t.y],
                                                mesh.positions[t.z]);
        const glm::vec3 p = surface_point(mesh, i, b);
        const float d = glm::distance(p, object_point);
        if (d >= nearest) continue;
        nearest = d;
        best = PickHit{i, b, 0.0f, p, p};
    }
    return best;
}

// What the heatmap shows at the hit: the object normal there (the face normal under flat shading)
// by the chosen normal transform of M and by M^-T, and the angle between them.
static std::optional<float> normal_error_degrees(const LabState& state, const Mesh& mesh, const PickHit& hit) {
    const glm::uvec3 t = mesh.triangles[hit.triangle];
    const glm::vec3& b = hit.barycentric;
    const glm::vec3 normal = state.shading == Shading::Flat
                                 ? mesh.face_normal(hit.triangle)
                                 : b.x * mesh.normals[t.x] + b.y * mesh.normals[t.y] + b.z * mesh.normals[t.z];
    const glm::mat3 model(model_matrix(state));
    return angle_degrees(normal_matrix(model, state.normal_transform).matrix * normal,
                         normal_matrix(model, NormalTransform::InverseTranspose).matrix * normal);
}

Readout make_readout(const LabState& state, const Mesh& mesh, glm::ivec2 image_size, const PickHit& hit) {
    const LightingFrame frame = make_lighting_frame(state, aspect_of(image_size));
    Readout r;
    r.hit = true;
    r.at = hit;
    r.at.world_position = model_matrix(state) * glm::vec4(hit.object_position, 1.0f);
    r.space = frame.space;
    r.sample = shade_surface(state, frame, mesh, hit.triangle, hit.barycentric);
    r.light = std::min(selected_light_index(state), int(r.sample.lights.size()) - 1);
    r.faces_away_from_light = r.selected_light().terms.n_dot_l <= 0.0f;
    r.faces_away_from_viewer = glm::dot(r.sample.n, r.sample.v) <= 0.0f;
    const LightingTerms& t = r.selected_light().terms;
    r.phong_factor = std::pow(std::max(0.0f, t.r_dot_v), state.exponent);
    r.blinn_factor = std::pow(std::max(0.0f, t.n_dot_h), blinn_exponent(state));
    r.light_position = glm::vec3(frame.lights.at(std::size_t(r.light)).position);
    const glm::vec4 light_eye = view_matrix(state.camera) * light_in_world(state, r.light);
    r.light_clip_w = (projection_matrix(state.camera, aspect_of(image_size)) * light_eye).w;
    if (frame.space != Space::Clip) r.eye = frame.eye;
    r.normal_error = normal_error_degrees(state, mesh, hit);
    return r;
}

Readout readout_at_pick(const LabState& state, const Mesh& mesh, glm::ivec2 view_size) {
    if (!state.pick.active) return Readout{};
    const auto hit = closest_surface_point(mesh, state.pick.position);
    return hit ? make_readout(state, mesh, view_size, *hit) : Readout{};
}

std::vector<Readout> band_readouts_at_pick(const LabState& state, const Mesh& mesh, glm::ivec2 view_size) {
    std::vector<Readout> readouts;
    if (state.compare.what == Compare::Off) return readouts;
    for (int band = 0; band < band_count(state); ++band)
        readouts.push_back(readout_at_pick(band_state(state, band), mesh, view_size));
    return readouts;
}

Readout make_readout(const LabState& state, const Mesh& mesh, glm::ivec2 image_size, glm::ivec2 pixel) {
    const auto hit = pick(
        mesh, model_matrix(state),
        pixel_ray(viewing_camera(state, float(image_size.x) / float(image_size.y)), image_size, glm::vec2(pixel)));
    Readout r;
    if (hit) r = make_readout(state, mesh, image_size, *hit);
    r.pixel = pixel;
    return r;
}

}  // namespace shadelab
