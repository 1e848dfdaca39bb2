// The mesh a state asks for: a built-in shape at its tessellation, or an OBJ file; refused with
// normal_map_errors (core/normal_map.h) where its normal map cannot be loaded or it lacks the
// texture coordinates that a normal map or tangent space needs.
#pragma once
#include "core/lab_state.h"
#include "core/obj_loader.h"

namespace shadelab {

// A relative OBJ path is taken relative to base_directory (the current directory by default).
ObjLoadResult load_state_mesh(const LabState& state, const std::filesystem::path& base_directory = {});

}  // namespace shadelab
