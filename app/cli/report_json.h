// The JSON report of `shadelab render --pick X,Y --report FILE`.
#pragma once
#include "core/picking.h"

#include <optional>
#include <string>

namespace shadelab {

std::string report_json(const LabState& state, const Readout& readout, std::optional<glm::vec3> pixel_color,
                        const std::vector<std::string>& warnings);

}  // namespace shadelab
