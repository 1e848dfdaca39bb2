// Animated GIFs as giflib's own reader sees them: the frame count, the size, each frame's delay,
// and the colours of each frame kept through its 256-colour map.
#include "core/gif_file.h"

#include "support/gif_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

using namespace shadelab;

namespace {

// A frame of one colour with a white square whose place depends on k.
Image frame(int k) {
    Image image(40, 30);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            const bool square = x >= 4 * k && x < 4 * k + 8 && y >= 10 && y < 18;
            std::uint8_t* p = image.at(x, y);
            p[0] = square ? 255 : std::uint8_t(20 * k);
            p[1] = square ? 255 : 40;
            p[2] = square ? 255 : 200;
            p[3] = 255;
        }
    return image;
}

// The largest difference of any channel between two images of one size.
int largest_difference(const Image& a, const Image& b) {
    int largest = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
        largest = std::max(largest, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    return largest;
}

}  // namespace

TEST(GifFile, FramesSizeDelayAndColoursReadBack) {
    GifEncoder encoder({40, 30}, 7);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(encoder.add_frame(frame(k)), std::nullopt);
    std::string error;
    const auto bytes = encoder.finish(error);
    ASSERT_TRUE(bytes) << error;
    EXPECT_EQ(bytes->substr(0, 6), "GIF89a");
    const auto gif = decode_gif(*bytes);
    ASSERT_TRUE(gif);
    EXPECT_EQ(gif->width, 40);
    EXPECT_EQ(gif->height, 30);
    ASSERT_EQ(gif->frames.size(), 3u);
    EXPECT_EQ(gif->delays, (std::vector<int>{7, 7, 7}));
    for (int k = 0; k < 3; ++k) {
        const Image expected = frame(k);
        // giflib's quantiser works on 5 bits a channel: within 8 of the original.
        EXPECT_LE(largest_difference(gif->frames[std::size_t(k)], expected), 8) << "frame " << k;
    }
    EXPECT_NE(gif->frames[0].rgba, gif->frames[1].rgba);
}

TEST(GifFile, AFrameOfTheWrongSizeIsRefusedAndNothingIsFinished) {
    GifEncoder encoder({40, 30}, 5);
    EXPECT_EQ(encoder.add_frame(Image(20, 30)), "GIF frame of 20x30, expected 40x30");
    std::string error;
    EXPECT_FALSE(encoder.finish(error));
    EXPECT_EQ(error, "GIF frame of 20x30, expected 40x30");
}

TEST(GifFile, DelaysAreHundredthsOfASecondAtLeastTwo) {
    EXPECT_EQ(gif_delay_centiseconds(10.0), 10);
    EXPECT_EQ(gif_delay_centiseconds(15.0), 7);  // 6.67 rounded
    EXPECT_EQ(gif_delay_centiseconds(50.0), 2);
    EXPECT_EQ(gif_delay_centiseconds(60.0), 2);  // browsers would show 1.67 as 10
}
