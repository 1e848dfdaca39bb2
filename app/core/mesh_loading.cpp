#include "core/mesh_loading.h"

#include "core/message_text.h"
#include "core/normal_map.h"

namespace shadelab {

static ObjLoadResult load_mesh(const LabState& state, const std::filesystem::path& base_directory) {
    if (is_builtin_mesh(state.mesh)) return {make_builtin_mesh(state.mesh, state.tessellation), {}};
    const std::filesystem::path path(state.mesh);
    if (path.extension() != ".obj")
        return {std::nullopt,
                {"mesh: " + in_quotes(state.mesh) +
                 " is not accepted: expected sphere, torus, cube, plane, teapot or a path to an .obj file"}};
    return load_obj(path.is_absolute() || base_directory.empty() ? path : base_directory / path);
}

ObjLoadResult load_state_mesh(const LabState& state, const std::filesystem::path& base_directory) {
    ObjLoadResult loaded = load_mesh(state, base_directory);
    if (!loaded.mesh) return loaded;
    std::vector<std::string> errors = normal_map_errors(state, *loaded.mesh);
    if (errors.empty()) return loaded;
    return {std::nullopt, std::move(errors)};
}

}  // namespace shadelab
