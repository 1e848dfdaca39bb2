// Indexed triangle meshes: the Mesh type, the built-in shapes (sphere, torus, cube, plane, teapot),
// area-weighted vertex normals, and fitting a mesh into the unit sphere.
#pragma once
#include <glm/glm.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace shadelab {

// An indexed triangle mesh in object coordinates. Triangles wind counter-clockwise seen from the
// front (outside); normals are unit length, one per vertex.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;                     // same size as positions
    std::vector<glm::uvec3> triangles;                  // indices into positions/normals
    glm::vec3 face_normal(std::size_t triangle) const;  // unit, from the winding; 0 if degenerate
    float bounding_radius() const;                      // max |p| over positions
};

// Radius 1, centred, poles on the y axis: s = max(3, tessellation) segments around and
// r = max(2, tessellation/2) rings from pole to pole. Each pole is one vertex with a fan of
// triangles, so no triangle is degenerate: 2 + (r-1)s vertices, 2s(r-1) triangles.
Mesh make_sphere(int tessellation);
// Major radius 0.7, minor 0.3, axis y: max(3, tessellation) segments around the axis and
// max(3, tessellation/2) around the tube.
Mesh make_torus(int tessellation);
// Side 1.2 (from -0.6 to 0.6, so it fits the view like the others), each face an n x n grid with n = max(1, tessellation/8). Hard edges: each
// face has its own vertices, with the face normal.
Mesh make_cube(int tessellation);
// The square [-1,1]^2 in the xy plane, facing +z, an n x n grid with n = max(1, tessellation/8).
Mesh make_plane(int tessellation);
// Newell's teapot, y up, n x n samples per patch with n = max(2, tessellation/4), scaled and
// centred so it fits the unit sphere (bounding_radius <= 1, close to 1). Patches are not welded:
// the vertices are each patch's n x n samples in turn, in the order of Newell's data.
Mesh make_teapot(int tessellation);

// Replaces normals: sum of unnormalised face cross products at each vertex, normalised. A vertex
// on no triangle with area has no such sum and gets (0,0,1), so every normal stays unit length.
void compute_area_weighted_normals(Mesh& mesh);
// Centre the bounding box at the origin and scale so bounding_radius() == 1 (a mesh whose
// positions all coincide is only centred).
void fit_unit_sphere(Mesh& mesh);

// The names accepted by make_builtin_mesh, in the order a UI lists them:
// {"sphere", "torus", "cube", "plane", "teapot"}.
const std::vector<std::string>& builtin_mesh_names();
bool is_builtin_mesh(const std::string& name);
// Precondition: is_builtin_mesh(name).
Mesh make_builtin_mesh(const std::string& name, int tessellation);

}  // namespace shadelab
