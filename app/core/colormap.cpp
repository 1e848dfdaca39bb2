#include "core/colormap.h"

#include <algorithm>

namespace shadelab {

glm::vec3 heat_color(float t) {
    static const glm::vec3 stops[] = {{0.267f, 0.005f, 0.329f},
                                      {0.229f, 0.322f, 0.546f},
                                      {0.128f, 0.567f, 0.551f},
                                      {0.369f, 0.789f, 0.383f},
                                      {0.993f, 0.906f, 0.144f}};
    const float x = std::clamp(t, 0.0f, 1.0f) * 4.0f;
    const int i = std::min(int(x), 3);
    return glm::mix(stops[i], stops[i + 1], x - float(i));
}

}  // namespace shadelab
