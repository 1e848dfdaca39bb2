// PNG files: what is written reads back pixel for pixel, with every encoding, opaque (written as
// RGB) or not (RGBA); the file is a PNG of the right type; nothing is written for no image.
#include "core/png_io.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

// A picture with gradients, flat areas and noise, so that every filter has something to do.
Image test_picture(bool opaque) {
    Image image(37, 23);
    unsigned noise = 12345;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            noise = noise * 1103515245u + 12345u;
            std::uint8_t* p = image.at(x, y);
            p[0] = std::uint8_t(x * 7);
            p[1] = std::uint8_t(y < 10 ? 40 : noise >> 24);
            p[2] = std::uint8_t(x * y);
            p[3] = opaque ? 255 : std::uint8_t(x * 6);
        }
    return image;
}

// The colour type byte of the IHDR chunk: 2 RGB, 6 RGBA.
int colour_type(const std::string& png) { return png.size() > 25 ? int(std::uint8_t(png[25])) : -1; }

}  // namespace

TEST(PngIo, EveryEncodingReadsBackPixelForPixel) {
    TempFolder folder;
    for (bool opaque : {true, false}) {
        const Image image = test_picture(opaque);
        for (int level : {0, 1, 6, 9})
            for (PngFilters filters : {PngFilters::None, PngFilters::Sub, PngFilters::Up, PngFilters::Paeth,
                                       PngFilters::Fast, PngFilters::All}) {
                const std::string png = encode_png(image, {level, filters});
                ASSERT_EQ(png.substr(1, 3), "PNG") << "level " << level;
                EXPECT_EQ(colour_type(png), opaque ? 2 : 6);
                const auto file = folder.write("p.png", png);
                const auto back = read_png(file);
                ASSERT_TRUE(back);
                EXPECT_EQ(back->width, image.width);
                EXPECT_EQ(back->height, image.height);
                EXPECT_EQ(back->rgba, image.rgba) << "level " << level << ", filters " << int(filters);
            }
    }
}

TEST(PngIo, WritePngWritesTheFileAndAnEmptyImageIsAnError) {
    TempFolder folder;
    const Image image = test_picture(true);
    EXPECT_FALSE(write_png(folder.path() / "a.png", image));
    const auto back = read_png(folder.path() / "a.png");
    ASSERT_TRUE(back);
    EXPECT_EQ(back->rgba, image.rgba);

    EXPECT_TRUE(encode_png(Image(0, 0)).empty());
    const auto error = write_png(folder.path() / "b.png", Image(0, 0));
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("b.png: cannot encode the PNG"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(folder.path() / "b.png"));
}
