// Indexed triangle meshes: the Mesh type, the built-in shapes (sphere, torus, cube, plane, teapot),
// area-weighted vertex normals, tangent frames, and fitting a mesh into the unit sphere.
#pragma once
#include <glm/glm.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace shadelab {

// An indexed triangle mesh in object coordinates. Triangles wind counter-clockwise seen from the
// front (outside); normals are unit length, one per vertex.
//
// A mesh with a parametrisation also has texture coordinates (u, v) and a tangent frame per
// vertex: T, unit and perpendicular to n, along the direction in which u grows; the handedness
// s = +-1; and B = s n x T, along the direction in which v grows. T, B, n are orthonormal, and
// s = -1 where the (u, v) map is mirrored (a model whose texture is reused on its two halves).
// The built-in shapes all have one; an OBJ file has one only where every face corner names a vt.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;                     // same size as positions
    std::vector<glm::uvec3> triangles;                  // indices into positions/normals
    std::vector<glm::vec2> texcoords = {};              // (u, v) per vertex, or empty: no parametrisation
    std::vector<glm::vec4> tangents = {};               // per vertex with texcoords: (T, s)
    glm::vec3 face_normal(std::size_t triangle) const;  // unit, from the winding; 0 if degenerate
    float bounding_radius() const;                      // max |p| over positions
    bool has_tangent_frame() const { return !tangents.empty(); }
    glm::vec3 bitangent(std::size_t vertex) const;  // B = s n x T; precondition: has_tangent_frame()
};

// Radius 1, centred, poles on the y axis: s = max(3, tessellation) segments around and
// r = max(2, tessellation/2) rings from pole to pole. u = azimuth / 2 pi (0 at +z, growing
// towards +x), v = 1 - polar angle / pi (1 at the north pole). Each ring has s + 1 vertices, the
// last at the place of the first with u = 1, so that u does not jump back across the seam; each
// pole is s vertices at the same place, one per triangle of its fan, with u in the middle of its
// segment. No triangle is degenerate: 2s + (r-1)(s+1) vertices, 2s(r-1) triangles.
Mesh make_sphere(int tessellation);
// Major radius 0.7, minor 0.3, axis y: max(3, tessellation) segments around the axis and
// max(3, tessellation/2) around the tube. u goes once around the axis, v once around the tube;
// the seams are doubled as the sphere's is: (segments + 1)(sides + 1) vertices.
Mesh make_torus(int tessellation);
// Side 1.2 (from -0.6 to 0.6, so it fits the view like the others), each face an n x n grid with
// n = max(1, tessellation/8). Hard edges: each face has its own vertices, with the face normal,
// and (u, v) from 0 to 1 across it.
Mesh make_cube(int tessellation);
// The square [-1,1]^2 in the xy plane, facing +z, an n x n grid with n = max(1, tessellation/8);
// u = (x + 1) / 2, v = (y + 1) / 2.
Mesh make_plane(int tessellation);
// Newell's teapot, y up, n x n samples per patch with n = max(2, tessellation/4), scaled and
// centred so it fits the unit sphere (bounding_radius <= 1, close to 1). Patches are not welded:
// the vertices are each patch's n x n samples in turn, in the order of Newell's data. (u, v) runs
// from 0 to 1 across each patch.
Mesh make_teapot(int tessellation);

// Replaces normals: sum of unnormalised face cross products at each vertex, normalised. A vertex
// on no triangle with area has no such sum and gets (0,0,1), so every normal stays unit length.
void compute_area_weighted_normals(Mesh& mesh);
// The tangent frame (T, s) at a point with unit normal n where the surface moves by dp_du when u
// grows and by dp_dv when v grows: T is dp_du made perpendicular to n (Gram-Schmidt) and unit,
// s = +1 where n x T points the way v grows, -1 where it points against it. Where dp_du has no
// part perpendicular to n (a degenerate parametrisation), T is dp_dv turned by -90 degrees about
// n, or, without that either, any unit vector perpendicular to n, with s = +1.
glm::vec4 tangent_frame(glm::vec3 n, glm::vec3 dp_du, glm::vec3 dp_dv);
// Replaces tangents from the positions, normals and texcoords (precondition: one per vertex):
// each triangle's dp/du and dp/dv from its (u, v) differences, weighted by its area and summed at
// its corners, then tangent_frame at each vertex. A triangle whose (u, v) span no area adds
// nothing.
void compute_uv_tangents(Mesh& mesh);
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
