// What `shadelab record` (and the window's Record group) animates, frame by frame, over a base
// state: an orbit of the camera once round its target, a sweep of one numeric parameter from one
// value to another (evenly, or evenly in its logarithm), or a toggle between two values of one
// parameter (the first half of the frames shows A, the second B). Every value a frame gets goes
// through the parameter table, so a frame can never hold a value --set would refuse.
#pragma once
#include "core/lab_state.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// The bounds of a recording, from the window and from `record` alike.
constexpr int kMinAnimationFrames = 2, kMaxAnimationFrames = 300;
constexpr float kMinAnimationFps = 1.0f, kMaxAnimationFps = 50.0f;  // GIF delays are hundredths: 50 fps is 2
constexpr glm::ivec2 kMaxAnimationSize{1920, 1080};

enum class AnimationKind { Orbit, Sweep, Toggle };

struct Animation {
    AnimationKind kind = AnimationKind::Orbit;
    std::string key;            // Sweep, Toggle: the parameter
    float from = 0, to = 0;     // Sweep: its ends (a vector or colour: every component)
    bool logarithmic = false;   // Sweep: even steps of log(value); both ends > 0
    std::string first, second;  // Toggle: the two values, as --set takes them
};

// "KEY=FROM..TO": a number, integer, vector or colour parameter and two numbers in its range (for
// a vector or colour both apply to each component). nullopt and a message saying what is wrong
// and what is accepted.
std::optional<Animation> parse_sweep(std::string_view text, bool logarithmic, std::string& error);

// "KEY=A,B": any parameter and two values it accepts (a vector or colour: six numbers, x,y,z of A
// then of B).
std::optional<Animation> parse_toggle(std::string_view text, std::string& error);

// Frame `frame` of `frames` (0-based): the orbit turns 360/frames degrees a frame, so the last
// frame leads back to the first; a sweep runs from `from` at the first frame to `to` at the last.
LabState animation_frame(const LabState& base, const Animation& animation, int frame, int frames);

// What is wrong with the frames' states (a toggle may break a relation, light.selected above
// lights): "frame N: PROBLEM", at most four lines; empty when every frame is valid.
std::vector<std::string> invalid_frames(const LabState& base, const Animation& animation, int frames);

}  // namespace shadelab
