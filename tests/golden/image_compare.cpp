#include "golden/image_compare.h"

#include <algorithm>
#include <cstdlib>

namespace shadelab::test {

ImageComparison compare_images(const Image& expected, const Image& actual, int tolerance) {
    ImageComparison c;
    c.same_size = expected.width == actual.width && expected.height == actual.height;
    if (!c.same_size) return c;
    c.diff = Image(actual.width, actual.height);
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const std::uint8_t* e = expected.at(x, y);
            const std::uint8_t* a = actual.at(x, y);
            int largest = 0;
            for (int i = 0; i < 4; ++i) largest = std::max(largest, std::abs(int(e[i]) - int(a[i])));
            c.largest_difference = std::max(c.largest_difference, largest);
            std::uint8_t* d = c.diff.at(x, y);
            if (largest > tolerance) {
                ++c.differing_pixels;
                d[0] = 255, d[1] = 0, d[2] = 0;
            } else {
                const auto grey = std::uint8_t((a[0] + a[1] + a[2]) / 9);  // a third of the luminance
                d[0] = d[1] = d[2] = grey;
            }
            d[3] = 255;
        }
    return c;
}

Image side_by_side(const Image& expected, const Image& actual, const Image& diff) {
    const Image* parts[] = {&expected, &actual, &diff};
    int width = 0, height = 0;
    for (const Image* p : parts) width += p->width, height = std::max(height, p->height);
    Image out(width, height);
    int left = 0;
    for (const Image* p : parts) {
        for (int y = 0; y < p->height; ++y) std::copy_n(p->at(0, y), std::size_t(p->width) * 4, out.at(left, y));
        left += p->width;
    }
    return out;
}

}  // namespace shadelab::test
