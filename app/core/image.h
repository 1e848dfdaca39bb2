// An 8-bit RGBA image, rows top to bottom.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace shadelab {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * std::size_t(h) * 4, 0) {}
    std::uint8_t* at(int x, int y) { return &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4]; }
    const std::uint8_t* at(int x, int y) const {
        return &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
    }
    glm::vec3 color(int x, int y) const {  // RGB in 0..1
        const std::uint8_t* p = at(x, y);
        return glm::vec3(p[0], p[1], p[2]) / 255.0f;
    }
};

}  // namespace shadelab
