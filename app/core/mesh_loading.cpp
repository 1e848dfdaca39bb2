#include "core/mesh_loading.h"

#include "core/message_text.h"

namespace shadelab {

ObjLoadResult load_state_mesh(const LabState& state, const std::filesystem::path& base_directory) {
    if (is_builtin_mesh(state.mesh)) return {make_builtin_mesh(state.mesh, state.tessellation), {}};
    const std::filesystem::path path(state.mesh);
    if (path.extension() != ".obj")
        return {std::nullopt,
                {"mesh: " + in_quotes(state.mesh) +
                 " is not accepted: expected sphere, torus, cube, plane, teapot or a path to an .obj file"}};
    return load_obj(path.is_absolute() || base_directory.empty() ? path : base_directory / path);
}

}  // namespace shadelab
