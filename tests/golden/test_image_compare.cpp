// The comparison itself must catch what it is meant to catch.
#include "golden/image_compare.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(ImageCompare, CountsPixelsBeyondTheTolerance) {
    Image a(4, 2), b(4, 2);
    b.at(1, 0)[0] = 3;    // within tolerance 3
    b.at(2, 1)[2] = 10;   // beyond it
    b.at(3, 1)[3] = 200;  // alpha counts too
    const auto c = test::compare_images(a, b, 3);
    EXPECT_TRUE(c.same_size);
    EXPECT_EQ(c.differing_pixels, 2);
    EXPECT_EQ(c.largest_difference, 200);
    EXPECT_EQ(c.diff.at(2, 1)[0], 255);
    EXPECT_EQ(c.diff.at(1, 0)[0], 0);
}

TEST(ImageCompare, DifferentSizesNeverMatch) {
    EXPECT_FALSE(test::compare_images(Image(2, 2), Image(2, 3), 255).same_size);
}

TEST(ImageCompare, SideBySidePlacesTheThreeImages) {
    Image e(2, 1), a(2, 1), d(2, 1);
    a.at(0, 0)[1] = 7;
    d.at(1, 0)[2] = 9;
    const Image s = test::side_by_side(e, a, d);
    EXPECT_EQ(s.width, 6);
    EXPECT_EQ(s.at(2, 0)[1], 7);
    EXPECT_EQ(s.at(5, 0)[2], 9);
}
