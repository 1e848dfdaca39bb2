// The Utah teapot: each of Newell's 32 bicubic Bezier patches (teapot_patches.cpp) sampled on an
// n x n grid, turned y up, with normals and tangent frames from the patch derivatives.
#include "core/mesh.h"

#include <algorithm>

namespace shadelab {

extern const int kTeapotPatches[32][16];
extern const float kTeapotControlPoints[306][3];

namespace {

using Patch = glm::vec3[4][4];  // patch[i][j]: u moves from row i to row i+1, v along a row

// Patch p's control points, turned from the data's z up to y up: (x, y, z) -> (x, z, -y).
void load_patch(int p, Patch& patch) {
    for (int k = 0; k < 16; ++k) {
        const float* c = kTeapotControlPoints[kTeapotPatches[p][k]];
        patch[k / 4][k % 4] = glm::vec3(c[0], c[2], -c[1]);
    }
}

// a + t(b - a), exact at t = 0, at t = 1 and where a == b, so that a patch edge whose control
// points coincide (the lid's and the bottom's centres) yields exactly one point.
glm::vec3 lerp(const glm::vec3& a, const glm::vec3& b, float t) {
    return t < 0.5f ? a + t * (b - a) : b - (1.0f - t) * (b - a);
}

struct CurveSample {
    glm::vec3 point;
    glm::vec3 tangent;  // d point / dt
};

// De Casteljau's evaluation of the cubic Bezier curve c at t.
CurveSample bezier(const glm::vec3 (&c)[4], float t) {
    const glm::vec3 ab = lerp(c[0], c[1], t), bc = lerp(c[1], c[2], t), cd = lerp(c[2], c[3], t);
    const glm::vec3 abc = lerp(ab, bc, t), bcd = lerp(bc, cd, t);
    return {lerp(abc, bcd, t), 3.0f * (bcd - abc)};
}

// A point of a Bezier patch at (u, v), with the patch's partial derivatives there.
struct PatchPoint {
    glm::vec3 point;
    glm::vec3 du, dv;
};

PatchPoint evaluate(const Patch& patch, float u, float v) {
    glm::vec3 across_u[4];  // the curve in v at this u
    glm::vec3 across_v[4];  // the curve in u at this v
    for (int k = 0; k < 4; ++k) {
        const glm::vec3 column[4] = {patch[0][k], patch[1][k], patch[2][k], patch[3][k]};
        across_u[k] = bezier(column, u).point;
        across_v[k] = bezier(patch[k], v).point;
    }
    const CurveSample in_v = bezier(across_u, v);
    return {in_v.point, bezier(across_v, u).tangent, in_v.tangent};
}

// The derivatives that give the outward normal dv x du at (u, v). Where one of them vanishes (an
// edge collapsed to a point), the normal there is the limit of the normals next to it: take them a
// little way into the patch.
PatchPoint derivatives_for_normal(const Patch& patch, float u, float v) {
    const auto inward = [](float t) { return t + 1e-3f * (0.5f - t); };
    const PatchPoint s = evaluate(patch, u, v);
    const float scale = std::max(glm::length(s.du), glm::length(s.dv));
    if (glm::length(glm::cross(s.dv, s.du)) > 1e-6f * scale * scale) return s;
    return evaluate(patch, inward(u), inward(v));
}

}  // namespace

Mesh make_teapot(int tessellation) {
    const int n = std::max(2, tessellation / 4);
    const auto steps = static_cast<float>(n - 1);
    Mesh mesh;
    for (int p = 0; p < 32; ++p) {
        Patch patch;
        load_patch(p, patch);
        const auto first = static_cast<unsigned>(mesh.positions.size());
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) {
                const float u = static_cast<float>(i) / steps, v = static_cast<float>(j) / steps;
                const PatchPoint d = derivatives_for_normal(patch, u, v);
                const glm::vec3 normal = glm::normalize(glm::cross(d.dv, d.du));
                mesh.positions.push_back(evaluate(patch, u, v).point);
                mesh.normals.push_back(normal);
                // The texture's (u, v) is the patch's (v, u): then T x B = n, as dv x du is outward.
                mesh.texcoords.emplace_back(v, u);
                mesh.tangents.push_back(tangent_frame(normal, d.dv, d.du));
            }
        }
        // Outward is dv x du, so the quad (i, j) (i, j+1) (i+1, j+1) (i+1, j) runs
        // counter-clockwise seen from outside.
        const auto row = static_cast<unsigned>(n);
        for (unsigned i = 0; i + 1 < row; ++i) {
            for (unsigned j = 0; j + 1 < row; ++j) {
                const unsigned a = first + i * row + j;
                mesh.triangles.emplace_back(a, a + 1, a + row + 1);
                mesh.triangles.emplace_back(a, a + row + 1, a + row);
            }
        }
    }
    // Where a patch edge is collapsed to a point, one triangle of each quad along it has no area
    // (and with n = 2, the spout tip's patches are flat lines).
    std::erase_if(mesh.triangles, [&](const glm::uvec3& t) {
        const glm::vec3& a = mesh.positions[t.x];
        return glm::cross(mesh.positions[t.y] - a, mesh.positions[t.z] - a) == glm::vec3(0.0f);
    });
    fit_unit_sphere(mesh);
    return mesh;
}

}  // namespace shadelab
