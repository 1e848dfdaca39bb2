#include "render/gpu_mesh.h"

#include <cstddef>
#include <vector>

namespace shadelab {

namespace {

struct SmoothVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 texcoord;  // (0, 0) and
    glm::vec4 tangent;   // (0, 0, 0, 0) for a mesh without a tangent frame (never read then)
};

struct FlatVertex {
    glm::vec3 position;
    glm::vec3 face_normal;
    glm::vec3 centroid;
};

void attribute(GLuint index, GLsizei stride, std::size_t offset, GLint components = 3) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
}

template <class Vertex>
void upload(GLenum target, GLuint buffer, const std::vector<Vertex>& data) {
    glBindBuffer(target, buffer);
    glBufferData(target, GLsizeiptr(data.size() * sizeof(Vertex)), data.data(), GL_STATIC_DRAW);
}

}  // namespace

GpuMesh::GpuMesh(const Mesh& mesh) {
    std::vector<SmoothVertex> smooth;
    smooth.reserve(mesh.positions.size());
    const bool framed = mesh.has_tangent_frame();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        smooth.push_back({mesh.positions[i], mesh.normals[i], framed ? mesh.texcoords[i] : glm::vec2(0.0f),
                          framed ? mesh.tangents[i] : glm::vec4(0.0f)});
    std::vector<FlatVertex> flat;
    flat.reserve(mesh.triangles.size() * 3);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 corners = mesh.triangles[t];
        const glm::vec3 centroid = (mesh.positions[corners.x] + mesh.positions[corners.y] + mesh.positions[corners.z]) /
                                   3.0f;
        for (int i = 0; i < 3; ++i) flat.push_back({mesh.positions[corners[i]], mesh.face_normal(t), centroid});
    }
    index_count_ = GLsizei(mesh.triangles.size() * 3);
    flat_vertex_count_ = GLsizei(flat.size());

    glGenBuffers(3, buffers_);
    glGenVertexArrays(1, &smooth_vertex_array_);
    glBindVertexArray(smooth_vertex_array_);
    upload(GL_ARRAY_BUFFER, buffers_[0], smooth);
    upload(GL_ELEMENT_ARRAY_BUFFER, buffers_[1], mesh.triangles);
    attribute(0, sizeof(SmoothVertex), offsetof(SmoothVertex, position));
    attribute(1, sizeof(SmoothVertex), offsetof(SmoothVertex, normal));
    attribute(3, sizeof(SmoothVertex), offsetof(SmoothVertex, texcoord), 2);
    attribute(4, sizeof(SmoothVertex), offsetof(SmoothVertex, tangent), 4);

    glGenVertexArrays(1, &flat_vertex_array_);
    glBindVertexArray(flat_vertex_array_);
    upload(GL_ARRAY_BUFFER, buffers_[2], flat);
    attribute(0, sizeof(FlatVertex), offsetof(FlatVertex, position));
    attribute(1, sizeof(FlatVertex), offsetof(FlatVertex, face_normal));
    attribute(2, sizeof(FlatVertex), offsetof(FlatVertex, centroid));
    glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
    glDeleteBuffers(3, buffers_);
    glDeleteVertexArrays(1, &smooth_vertex_array_);
    glDeleteVertexArrays(1, &flat_vertex_array_);
}

void GpuMesh::draw(Shading shading) const {
    if (shading == Shading::Flat) {
        glBindVertexArray(flat_vertex_array_);
        glDrawArrays(GL_TRIANGLES, 0, flat_vertex_count_);
    } else {
        glBindVertexArray(smooth_vertex_array_);
        glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
}

}  // namespace shadelab
