// A mesh on the GPU, twice: indexed with its vertex normals (Gouraud and Phong shading, where
// the vertex cache shares each vertex between its triangles), and one vertex per triangle corner
// carrying its triangle's face normal and centroid (flat shading lights with those, not with the
// shared normals).
#pragma once
#include "core/lab_state.h"
#include "core/mesh.h"
#include "render/gl.h"

namespace shadelab {

class GpuMesh {
public:
    explicit GpuMesh(const Mesh& mesh);
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // Attributes: 0 position, 1 normal (the face normal for flat shading), 2 triangle centroid (flat),
    // 3 texture coordinates and 4 tangent (T, s) (Gouraud and Phong).
    void draw(Shading shading) const;

private:
    GLuint smooth_vertex_array_ = 0, flat_vertex_array_ = 0;
    GLuint buffers_[3] = {};  // smooth vertices, smooth indices, flat vertices
    GLsizei index_count_ = 0, flat_vertex_count_ = 0;
};

}  // namespace shadelab
