#include "core/gif_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <gif_lib.h>
#include <unordered_map>
#include <vector>

namespace shadelab {

namespace {

constexpr int kColors = 256;
constexpr std::size_t kFlatShare = 500;  // a colour of at least 1/500 of the pixels is a flat area's
constexpr std::size_t kMostFlatColors = 64;

int append_bytes(GifFileType* gif, const GifByteType* data, int length) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), std::size_t(length));
    return length;
}

// The colours of large flat areas (the background, the panels), most common first: they go into
// the palette exactly, so that dithering leaves them flat instead of mixing their nearest median-cut
// colours into a grain of another tint.
std::vector<GifColorType> flat_colors(const Image& frame, std::size_t at_most) {
    std::unordered_map<std::uint32_t, std::size_t> counts;
    const std::size_t pixels = std::size_t(frame.width) * std::size_t(frame.height);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* p = &frame.rgba[4 * i];
        ++counts[std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]];
    }
    std::vector<std::pair<std::size_t, std::uint32_t>> common;
    for (const auto& [color, count] : counts)
        if (count * kFlatShare >= pixels) common.emplace_back(count, color);
    std::sort(common.rbegin(), common.rend());
    if (common.size() > at_most) common.resize(at_most);
    std::vector<GifColorType> colors;
    for (const auto& [count, c] : common)
        colors.push_back({GifByteType(c >> 16), GifByteType(c >> 8 & 0xff), GifByteType(c & 0xff)});
    return colors;
}

// The palette entry nearest a colour, remembered for each colour at 6 bits a channel.
class NearestColor {
public:
    NearestColor(const std::vector<GifColorType>& palette, int colors)
        : palette_(palette), colors_(colors), cache_(std::size_t(1) << 18, -1) {}

    int operator()(glm::ivec3 c) {
        std::int16_t& known = cache_[std::size_t((c.x >> 2) << 12 | (c.y >> 2) << 6 | (c.z >> 2))];
        if (known >= 0) return known;
        int best = 0, best_distance = 1 << 30;
        for (int i = 0; i < colors_; ++i) {
            const glm::ivec3 d = c - glm::ivec3(palette_[std::size_t(i)].Red, palette_[std::size_t(i)].Green,
                                                palette_[std::size_t(i)].Blue);
            const int distance = d.x * d.x + d.y * d.y + d.z * d.z;
            if (distance < best_distance) best = i, best_distance = distance;
        }
        known = std::int16_t(best);
        return best;
    }

private:
    const std::vector<GifColorType>& palette_;
    int colors_;
    std::vector<std::int16_t> cache_;
};

// Floyd-Steinberg: each pixel takes the palette colour nearest its own plus the error its
// neighbours passed on, and passes its own error on (7/16 to the right, 3/16, 5/16 and 1/16 to the
// row below). Smooth shading then becomes a fine grain instead of the contour bands that 256
// colours draw, which would look like a shading artefact of their own.
std::vector<GifByteType> dither(const Image& frame, const std::vector<GifColorType>& palette, int colors) {
    NearestColor nearest(palette, colors);
    const std::size_t width = std::size_t(frame.width);
    std::vector<GifByteType> indices(width * std::size_t(frame.height));
    std::vector<glm::vec3> error(width + 2, glm::vec3(0.0f)), below(width + 2, glm::vec3(0.0f));
    for (int y = 0; y < frame.height; ++y) {
        for (std::size_t x = 0; x < width; ++x) {
            const std::uint8_t* p = &frame.rgba[4 * (std::size_t(y) * width + x)];
            // Clamped: an error that no palette colour can take back would otherwise grow without bound.
            const glm::vec3 wanted = glm::clamp(glm::vec3(p[0], p[1], p[2]) + error[x + 1], 0.0f, 255.0f);
            const int index = nearest(glm::ivec3(glm::round(wanted)));
            indices[std::size_t(y) * width + x] = GifByteType(index);
            const GifColorType& got = palette[std::size_t(index)];
            const glm::vec3 e = wanted - glm::vec3(got.Red, got.Green, got.Blue);
            error[x + 2] += e * (7.0f / 16.0f);
            below[x] += e * (3.0f / 16.0f);
            below[x + 1] += e * (5.0f / 16.0f);
            below[x + 2] += e * (1.0f / 16.0f);
        }
        std::swap(error, below);
        std::fill(below.begin(), below.end(), glm::vec3(0.0f));
    }
    return indices;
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
    std::vector<GifColorType> palette = flat_colors(frame, kMostFlatColors);
    const int flat = int(palette.size());
    int colors = kColors - flat;  // giflib's median cut chooses the rest
    palette.resize(kColors);
    if (GifQuantizeBuffer(unsigned(size_.x), unsigned(size_.y), &colors, red.data(), green.data(), blue.data(),
                          indices.data(), palette.data() + flat) == GIF_ERROR)
        return fail("colours", D_GIF_ERR_NOT_ENOUGH_MEM);
    indices = dither(frame, palette, flat + colors);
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
