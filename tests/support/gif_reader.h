// Reading an animated GIF back with giflib's own reader (DGifSlurp), for the tests of what
// core/gif_file.h and `shadelab record` write: each frame's pixels through its colour map, and
// its delay.
#pragma once
#include "core/image.h"

#include <cstring>
#include <gif_lib.h>
#include <optional>
#include <string>
#include <vector>

struct DecodedGif {
    int width = 0, height = 0;
    std::vector<shadelab::Image> frames;
    std::vector<int> delays;  // hundredths of a second, per frame (-1: no graphics control block)
};

// nullopt when giflib cannot read bytes as a GIF.
inline std::optional<DecodedGif> decode_gif(const std::string& bytes) {
    struct Reader {
        const std::string* bytes;
        std::size_t at = 0;
    } reader{&bytes};
    const auto read = [](GifFileType* gif, GifByteType* out, int length) -> int {
        auto* r = static_cast<Reader*>(gif->UserData);
        const std::size_t n = std::min(std::size_t(length), r->bytes->size() - r->at);
        std::memcpy(out, r->bytes->data() + r->at, n);
        r->at += n;
        return int(n);
    };
    int error = 0;
    GifFileType* gif = DGifOpen(&reader, read, &error);
    if (!gif) return std::nullopt;
    if (DGifSlurp(gif) == GIF_ERROR) {
        DGifCloseFile(gif, &error);
        return std::nullopt;
    }
    DecodedGif decoded{gif->SWidth, gif->SHeight, {}, {}};
    for (int i = 0; i < gif->ImageCount; ++i) {
        const SavedImage& saved = gif->SavedImages[i];
        const ColorMapObject* map = saved.ImageDesc.ColorMap ? saved.ImageDesc.ColorMap : gif->SColorMap;
        shadelab::Image image(saved.ImageDesc.Width, saved.ImageDesc.Height);
        for (int p = 0; p < image.width * image.height; ++p) {
            const GifColorType c = map ? map->Colors[saved.RasterBits[p]] : GifColorType{0, 0, 0};
            image.rgba[4 * std::size_t(p)] = c.Red;
            image.rgba[4 * std::size_t(p) + 1] = c.Green;
            image.rgba[4 * std::size_t(p) + 2] = c.Blue;
            image.rgba[4 * std::size_t(p) + 3] = 255;
        }
        decoded.frames.push_back(std::move(image));
        GraphicsControlBlock control{};
        decoded.delays.push_back(DGifSavedExtensionToGCB(gif, i, &control) == GIF_OK ? control.DelayTime : -1);
    }
    DGifCloseFile(gif, &error);
    return decoded;
}
