// The frames of a recorded animation, decoded with giflib's reader, against reviewed images
// (tests/golden/record/NAME-frameN.png; same tolerance and budget as the other goldens): `shadelab
// record` of an orbit with a pick, three frames a third of a turn apart, the arrows and their
// labels following the surface. With SHADELAB_UPDATE_GOLDENS=1 the frames become the goldens.
#include "core/png_io.h"
#include "golden/golden_support.h"
#include "support/gif_reader.h"
#include "support/run_process.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

TEST(RecordGoldens, AnOrbitsFramesMatchTheirReviewedImages) {
    const fs::path output = fs::path(SHADELAB_GOLDEN_OUTPUT) / "record";
    fs::create_directories(output);
    const fs::path gif_file = output / "orbit.gif";
    fs::remove(gif_file);
    const test::ProcessResult run = test::run_process(
        SHADELAB_EXE, {"record", "--size", "320x240", "--set", "pick.active=on", "--set",
                       "pick.position=0.35,0.3,0.888", "--orbit", "0.2", "--fps", "15", "--out", gif_file.string()});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::ifstream in(gif_file, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const auto gif = decode_gif(bytes.str());
    ASSERT_TRUE(gif) << gif_file << " does not decode";
    ASSERT_EQ(gif->frames.size(), 3u);  // 0.2 s at 15 fps
    const fs::path golden_dir = test::golden_directory() / "record";
    if (test::updating_goldens()) fs::create_directories(golden_dir);
    for (std::size_t i = 0; i < gif->frames.size(); ++i) {
        const std::string name = "orbit-frame" + std::to_string(i + 1);
        const fs::path golden_file = golden_dir / (name + ".png");
        if (test::updating_goldens()) {
            EXPECT_FALSE(write_png(golden_file, gif->frames[i])) << "cannot write " << golden_file;
            continue;
        }
        const std::string problem = test::compare_with_golden(golden_file, gif->frames[i], output, name);
        EXPECT_TRUE(problem.empty()) << problem;
    }
}
