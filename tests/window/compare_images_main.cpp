// compare_images EXPECTED ACTUAL DIFF: exit 0 when the images match within the golden tolerance,
// else write the diff image and exit 1. Used by the window tests.
#include "core/png_io.h"
#include "golden/image_compare.h"

#include <iostream>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: compare_images EXPECTED.png ACTUAL.png DIFF.png\n";
        return 2;
    }
    const auto expected = shadelab::read_png(argv[1]);
    const auto actual = shadelab::read_png(argv[2]);
    if (!expected || !actual) {
        std::cerr << "compare_images: cannot read " << (expected ? argv[2] : argv[1]) << "\n";
        return 2;
    }
    const auto c = shadelab::test::compare_images(*expected, *actual, 3);
    const int budget = actual->width * actual->height / 1000;
    std::cout << c.differing_pixels << " pixels differ (budget " << budget << "), largest difference "
              << c.largest_difference << "\n";
    if (c.same_size && c.differing_pixels <= budget) return 0;
    if (c.same_size) shadelab::write_png(argv[3], c.diff);
    return 1;
}
