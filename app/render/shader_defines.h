// The numbers C++ and GLSL share: every enum value a shader tests (Shading and Lighting of
// core/lab_state.h, OverlayMode of render/overlay_mode.h), and the size of the light arrays
// (MAX_LIGHTS, core's kMaxLights), becomes a `#define NAME VALUE` that the shader loader puts at
// the top of every stage. The GLSL files only use the names, so they cannot
// disagree with the C++ enums, and a misspelt name does not compile.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

struct ShaderConstant {
    std::string name;  // e.g. SHADING_FLAT
    int value;         // e.g. int(Shading::Flat)
};

// Each enum's values in order, then MAX_LIGHTS.
const std::vector<ShaderConstant>& shader_constants();

// What is wrong with a name in a shader that starts like a constant ("SHADING_") but is none of
// them; nothing for any other name. The loader refuses such a name, since a driver may read an
// unknown name in an #if as 0 without a word (Mesa does).
std::optional<std::string> misnamed_constant(const std::string& name);

// "#define SHADING_FLAT 0\n..." for all of them.
std::string shader_defines();

}  // namespace shadelab
