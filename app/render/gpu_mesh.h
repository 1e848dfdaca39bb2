// A mesh on the GPU, one vertex per triangle corner so that each corner can carry its
// triangle's face normal and centroid (flat shading lights with those, not the shared normals).
#pragma once
#include "core/mesh.h"
#include "render/gl.h"

namespace shadelab {

class GpuMesh {
public:
    explicit GpuMesh(const Mesh& mesh);
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    void draw() const;

private:
    GLuint vertex_array_ = 0;
    GLuint buffer_ = 0;
    GLsizei vertex_count_ = 0;
};

}  // namespace shadelab
