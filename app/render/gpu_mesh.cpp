#include "render/gpu_mesh.h"

#include <cstddef>
#include <vector>

namespace shadelab {

namespace {
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 face_normal;
    glm::vec3 centroid;
};
}  // namespace

GpuMesh::GpuMesh(const Mesh& mesh) {
    std::vector<Vertex> vertices;
    vertices.reserve(mesh.triangles.size() * 3);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 corners = mesh.triangles[t];
        const glm::vec3 face_normal = mesh.face_normal(t);
        const glm::vec3 centroid =
            (mesh.positions[corners.x] + mesh.positions[corners.y] + mesh.positions[corners.z]) / 3.0f;
        for (int i = 0; i < 3; ++i)
            vertices.push_back({mesh.positions[corners[i]], mesh.normals[corners[i]], face_normal, centroid});
    }
    vertex_count_ = GLsizei(vertices.size());

    glGenVertexArrays(1, &vertex_array_);
    glBindVertexArray(vertex_array_);
    glGenBuffers(1, &buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STATIC_DRAW);
    const std::size_t offsets[] = {offsetof(Vertex, position), offsetof(Vertex, normal),
                                   offsetof(Vertex, face_normal), offsetof(Vertex, centroid)};
    for (GLuint i = 0; i < 4; ++i) {
        glEnableVertexAttribArray(i);
        glVertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsets[i]));
    }
    glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
    glDeleteBuffers(1, &buffer_);
    glDeleteVertexArrays(1, &vertex_array_);
}

void GpuMesh::draw() const {
    glBindVertexArray(vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
    glBindVertexArray(0);
}

}  // namespace shadelab
