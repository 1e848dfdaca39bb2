// Image comparison for the golden tests: a per-pixel tolerance and a budget of differing pixels,
// and the images that show a failure (actual, diff, expected | actual | diff side by side).
#pragma once
#include "core/image.h"

#include <string>

namespace shadelab::test {

struct ImageComparison {
    bool same_size = false;
    int differing_pixels = 0;    // pixels whose largest channel difference exceeds the tolerance
    int largest_difference = 0;  // over all pixels and channels, 0..255
    Image diff;                  // differing pixels in red over a dimmed copy of the actual image
};

ImageComparison compare_images(const Image& expected, const Image& actual, int tolerance);

Image side_by_side(const Image& expected, const Image& actual, const Image& diff);

}  // namespace shadelab::test
