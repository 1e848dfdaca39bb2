#include "render/shader_defines.h"

#include "core/lab_state.h"
#include "render/overlay_mode.h"

namespace shadelab {

const std::vector<ShaderConstant>& shader_constants() {
    static const std::vector<ShaderConstant> constants{
        {"SHADING_FLAT", int(Shading::Flat)},
        {"SHADING_GOURAUD", int(Shading::Gouraud)},
        {"SHADING_PHONG", int(Shading::Phong)},
        {"LIGHTING_PHONG", int(Lighting::Phong)},
        {"LIGHTING_BLINN_PHONG", int(Lighting::BlinnPhong)},
        {"OVERLAY_MODE_HEADLIGHT", int(OverlayMode::Headlight)},
        {"OVERLAY_MODE_EMISSIVE", int(OverlayMode::Emissive)},
        {"OVERLAY_MODE_HALO", int(OverlayMode::Halo)},
        {"MAX_LIGHTS", kMaxLights},
        {"OVERLAY_MODE_OUTLINE", int(OverlayMode::Outline)},
    };
    return constants;
}

std::optional<std::string> misnamed_constant(const std::string& name) {
    for (const char* prefix : {"SHADING_", "LIGHTING_", "OVERLAY_MODE_"}) {
        if (name.rfind(prefix, 0) != 0) continue;
        std::string accepted;
        for (const ShaderConstant& c : shader_constants()) {
            if (c.name == name) return std::nullopt;
            if (c.name.rfind(prefix, 0) == 0) accepted += (accepted.empty() ? "" : ", ") + c.name;
        }
        return "'" + name + "' is not a constant the shader loader defines (" + accepted +
               "; see app/render/shader_defines.h)";
    }
    return std::nullopt;
}

std::string shader_defines() {
    std::string defines;
    for (const ShaderConstant& c : shader_constants())
        defines += "#define " + c.name + " " + std::to_string(c.value) + "\n";
    return defines;
}

}  // namespace shadelab
