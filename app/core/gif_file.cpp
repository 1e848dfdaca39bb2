#include "core/gif_file.h"

#include <algorithm>
#include <cmath>
#include <gif_lib.h>
#include <vector>

namespace shadelab {

namespace {

constexpr int kColors = 256;

int append_bytes(GifFileType* gif, const GifByteType* data, int length) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), std::size_t(length));
    return length;
}

}  // namespace

int gif_delay_centiseconds(double fps) { return std::max(2, int(std::lround(100.0 / fps))); }

GifEncoder::GifEncoder(glm::ivec2 size, int delay_centiseconds) : size_(size), delay_(delay_centiseconds) {
    int code = 0;
    gif_ = EGifOpen(&bytes_, append_bytes, &code);
    if (!gif_) {
        fail("open", code);
        return;
    }
    EGifSetGifVersion(gif_, true);  // GIF89a: frame delays and the loop
    if (EGifPutScreenDesc(gif_, size.x, size.y, 8, 0, nullptr) == GIF_ERROR) {
        fail("screen", gif_->Error);
        return;
    }
    // The Netscape application extension: loop forever (a count of 0).
    const GifByteType application[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    const GifByteType loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, sizeof application, application) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, sizeof loop, loop) == GIF_ERROR || EGifPutExtensionTrailer(gif_) == GIF_ERROR)
        fail("loop", gif_->Error);
}

GifEncoder::~GifEncoder() {
    if (gif_) EGifCloseFile(gif_, nullptr);
}

std::optional<std::string> GifEncoder::fail(const std::string& step, int code) {
    if (!error_) error_ = "GIF encoding failed (" + step + "): " + GifErrorString(code);
    return error_;
}

std::optional<std::string> GifEncoder::add_frame(const Image& frame) {
    if (error_) return error_;
    if (frame.width != size_.x || frame.height != size_.y) {
        error_ = "GIF frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", expected " +
                 std::to_string(size_.x) + "x" + std::to_string(size_.y);
        return error_;
    }
    const std::size_t pixels = std::size_t(size_.x) * std::size_t(size_.y);
    std::vector<GifByteType> red(pixels), green(pixels), blue(pixels), indices(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        red[i] = frame.rgba[4 * i];
        green[i] = frame.rgba[4 * i + 1];
        blue[i] = frame.rgba[4 * i + 2];
    }
    int colors = kColors;
    std::vector<GifColorType> palette(kColors);
    if (GifQuantizeBuffer(unsigned(size_.x), unsigned(size_.y), &colors, red.data(), green.data(), blue.data(),
                          indices.data(), palette.data()) == GIF_ERROR)
        return fail("colours", D_GIF_ERR_NOT_ENOUGH_MEM);
    GraphicsControlBlock control{DISPOSE_DO_NOT, false, delay_, NO_TRANSPARENT_COLOR};
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, int(length), extension) == GIF_ERROR)
        return fail("delay", gif_->Error);
    ColorMapObject* map = GifMakeMapObject(kColors, palette.data());  // a power of two, as GIF needs
    const bool described = EGifPutImageDesc(gif_, 0, 0, size_.x, size_.y, false, map) != GIF_ERROR;
    GifFreeMapObject(map);
    if (!described) return fail("frame", gif_->Error);
    for (int y = 0; y < size_.y; ++y)
        if (EGifPutLine(gif_, &indices[std::size_t(y) * std::size_t(size_.x)], size_.x) == GIF_ERROR)
            return fail("pixels", gif_->Error);
    ++frames_;
    return std::nullopt;
}

std::optional<std::string> GifEncoder::finish(std::string& error) {
    if (gif_ && !error_) {
        int code = 0;
        if (EGifCloseFile(gif_, &code) == GIF_ERROR) fail("close", code);
        gif_ = nullptr;  // closed (and freed) either way
    }
    if (error_) {
        error = *error_;
        return std::nullopt;
    }
    return std::move(bytes_);
}

}  // namespace shadelab
