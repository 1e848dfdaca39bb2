// OBJ models (core/obj_loader.h): any text gives a mesh or messages, never a crash; a mesh has
// finite positions and normals, one normal per position, and every triangle names its vertices;
// with texture coordinates, one per position and a unit tangent across its normal.
#include "core/obj_loader.h"
#include "fuzz_check.h"

#include <cmath>

using namespace shadelab;
using namespace shadelab::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const ObjLoadResult result = parse_obj(as_text(data, size), "fuzz.obj");
    require_messages(result.errors);
    require(result.errors.size() <= kMaxObjErrors + 1, "at most kMaxObjErrors errors and a count");
    if (!result.mesh) return 0;
    const Mesh& mesh = *result.mesh;
    require(mesh.normals.size() == mesh.positions.size(), "one normal per position");
    for (const glm::vec3& p : mesh.positions)
        require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "finite positions");
    for (const glm::vec3& n : mesh.normals)
        require(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z), "finite normals");
    require(mesh.texcoords.size() == mesh.tangents.size(), "a tangent frame exactly with texture coordinates");
    require(mesh.texcoords.empty() || mesh.texcoords.size() == mesh.positions.size(), "one (u, v) per position");
    for (std::size_t i = 0; i < mesh.tangents.size(); ++i) {
        const glm::vec3 t(mesh.tangents[i]);
        require(std::abs(glm::length(t) - 1.0f) < 1e-4f && std::abs(glm::dot(t, mesh.normals[i])) < 1e-4f,
                "unit tangents across the normal");
        require(std::abs(mesh.tangents[i].w) == 1.0f, "handedness +-1");
    }
    for (const auto& triangle : mesh.triangles)
        for (int corner = 0; corner < 3; ++corner)
            require(std::size_t(triangle[corner]) < mesh.positions.size(), "triangles name existing vertices");
    return 0;
}
