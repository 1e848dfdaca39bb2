// Animated GIF files through giflib (Debian's libgif): each frame gets its own 256 colours, its
// flat areas' colours exactly and the rest by giflib's median cut, and is dithered onto them
// (Floyd-Steinberg) so that smooth shading shows no bands; each is shown for a fixed delay, the
// whole looping forever. The file is built in memory and written at the end through
// core/atomic_file.h, so a recording that fails or is interrupted leaves no half-written GIF.
#pragma once
#include "core/image.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

struct GifFileType;

namespace shadelab {

class GifEncoder {
public:
    // Frames of size, each shown delay_centiseconds (GIF counts in hundredths of a second).
    GifEncoder(glm::ivec2 size, int delay_centiseconds);
    ~GifEncoder();
    GifEncoder(const GifEncoder&) = delete;
    GifEncoder& operator=(const GifEncoder&) = delete;

    // Appends a frame of the encoder's size; an error message (giflib's reason) on failure.
    std::optional<std::string> add_frame(const Image& frame);
    // Ends the file and returns its bytes; nullopt and error if giflib failed at any point.
    std::optional<std::string> finish(std::string& error);

    int frames() const { return frames_; }

private:
    std::optional<std::string> fail(const std::string& step, int code);

    GifFileType* gif_ = nullptr;
    std::string bytes_;
    glm::ivec2 size_;
    int delay_;
    int frames_ = 0;
    std::optional<std::string> error_;  // the first failure; the encoder then does nothing more
};

// The delay of a frame at fps frames per second, in the hundredths GIF counts in (at least 2:
// browsers show shorter delays as 10).
int gif_delay_centiseconds(double fps);

}  // namespace shadelab
