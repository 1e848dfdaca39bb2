// `shadelab record`: an orbit, a sweep and a toggle as GIFs that giflib's reader decodes with the
// frames, size and delay asked for and content that changes from frame to frame; every kind of
// bad input, with its bounds, and no file left behind.
#include "cli/cli_fixture.h"

#include "support/gif_reader.h"

namespace shadelab::test {
namespace {

using Record = CliTest;

DecodedGif read_gif(const std::filesystem::path& file) {
    const auto gif = decode_gif(read_file(file));
    EXPECT_TRUE(gif) << file << " is not a GIF giflib reads";
    return gif.value_or(DecodedGif{});
}

TEST_F(Record, AnOrbitHasSecondsTimesFpsFramesThatChange) {
    const auto r = shadelab(
        {"record", "--size", "64x48", "--set", "mesh=teapot", "--orbit", "0.4", "--fps", "10", "--out", "orbit.gif"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");  // stderr is no terminal here: no progress bar
    const DecodedGif gif = read_gif(path("orbit.gif"));
    EXPECT_EQ(gif.width, 64);
    EXPECT_EQ(gif.height, 48);
    ASSERT_EQ(gif.frames.size(), 4u);
    EXPECT_EQ(gif.delays, (std::vector<int>{10, 10, 10, 10}));
    for (std::size_t i = 1; i < gif.frames.size(); ++i) EXPECT_NE(gif.frames[i].rgba, gif.frames[i - 1].rgba) << i;
    EXPECT_EQ(outputs(), std::set<std::string>{"orbit.gif"});
}

TEST_F(Record, ASweepAndAToggleChangeThePicture) {
    auto r = shadelab({"record", "--size", "48x36", "--sweep", "blinn_exponent=1..256", "--log", "--set",
                       "lighting=blinn-phong", "--frames", "3", "--fps", "25", "--out", "sweep.gif"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    DecodedGif gif = read_gif(path("sweep.gif"));
    ASSERT_EQ(gif.frames.size(), 3u);
    EXPECT_EQ(gif.delays, (std::vector<int>{4, 4, 4}));
    EXPECT_NE(gif.frames[0].rgba, gif.frames[2].rgba);
    r = shadelab({"record", "--size", "48x36", "--toggle", "shading=flat,phong", "--frames", "2", "--out", "t.gif"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    gif = read_gif(path("t.gif"));
    ASSERT_EQ(gif.frames.size(), 2u);
    EXPECT_NE(gif.frames[0].rgba, gif.frames[1].rgba);
}

TEST_F(Record, WhatToAnimateIsNeededOnceAndTheOutputMustBeAGif) {
    EXPECT_BAD_INPUT(shadelab({"record", "--out", "a.gif"}),
                     "record needs what to animate: --orbit SECONDS, --sweep KEY=FROM..TO or --toggle KEY=A,B");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "2", "--toggle", "shading=flat,phong", "--out", "a.gif"}),
                     "--orbit, --sweep and --toggle exclude each other: give one");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "2"}), "record needs --out FILE.gif");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "2", "--out", "a.mp4"}),
                     "--out 'a.mp4': MP4 is not available in this version of shadelab; record writes .gif (giflib)");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "2", "--out", "a.png"}), "--out 'a.png' must end in .gif");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "2", "--out", "missing/a.gif"}),
                     "--out 'missing/a.gif': the folder 'missing' does not exist");
}

TEST_F(Record, BadParametersAndBoundsAreNamed) {
    EXPECT_BAD_INPUT(shadelab({"record", "--sweep", "blinn_exponnt=1..256", "--out", "a.gif"}),
                     "--sweep 'blinn_exponnt=1..256': unknown key 'blinn_exponnt'");
    EXPECT_BAD_INPUT(shadelab({"record", "--sweep", "blinn_exponent=0..256", "--out", "a.gif"}),
                     "--sweep 'blinn_exponent=0..256': the sweep's end 0 is out of range for blinn_exponent: "
                     "expected a number in [1, 8192]");
    EXPECT_BAD_INPUT(shadelab({"record", "--sweep", "shading=1..3", "--out", "a.gif"}),
                     "--sweep 'shading=1..3': cannot sweep 'shading': it is a choice");
    EXPECT_BAD_INPUT(shadelab({"record", "--log", "--orbit", "2", "--out", "a.gif"}), "--log goes with --sweep only");
    EXPECT_BAD_INPUT(shadelab({"record", "--toggle", "shading=flat,phong", "--frames", "1", "--out", "a.gif"}),
                     "--frames '1' is not accepted: expected a whole number of frames from 2 to 300");
    EXPECT_BAD_INPUT(shadelab({"record", "--toggle", "shading=flat,phong", "--fps", "60", "--out", "a.gif"}),
                     "--fps '60' is not accepted: expected frames per second, a number from 1 to 50");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "100", "--out", "a.gif"}),
                     "--orbit '100' is not accepted: expected seconds that make 2 to 300 frames at 15 fps");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "2", "--frames", "10", "--out", "a.gif"}),
                     "--frames does not go with --orbit: its frames are SECONDS x --fps");
    EXPECT_BAD_INPUT(shadelab({"record", "--orbit", "2", "--size", "3840x2160", "--out", "a.gif"}),
                     "--size '3840x2160' is not accepted: expected WxH, from 1x1 to 1920x1080 (for example 640x480)");
    EXPECT_BAD_INPUT(shadelab({"record", "--toggle", "light.selected=1,2", "--frames", "2", "--out", "a.gif"}),
                     "frame 2: ");
}

}  // namespace
}  // namespace shadelab::test
