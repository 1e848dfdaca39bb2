// The golden images: each tests/golden/NAME.state is rendered through the same path as
// `shadelab render --state NAME.state` and compared with tests/golden/NAME.png.
//
// A line "#! ARGS" in a state file adds command-line arguments (default size 320x240).
// On a failure, tests/golden-output/ in the build folder receives NAME.actual.png,
// NAME.diff.png and NAME.side-by-side.png (expected | actual | diff).
// `./lab update-goldens` (SHADELAB_UPDATE_GOLDENS=1) writes the renders as the new goldens:
// look at every one before committing it.
#include "cli/exit_codes.h"
#include "cli/render_command.h"
#include "golden/image_compare.h"
#include "render/png_io.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

constexpr int kTolerance = 3;                    // per channel, 0..255
constexpr double kBudget = 0.001;                // fraction of pixels allowed to exceed it
const fs::path kGoldenDir = fs::path(SHADELAB_SOURCE_DIR) / "tests" / "golden";

std::vector<std::string> golden_names() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(kGoldenDir))
        if (entry.path().extension() == ".state") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> extra_arguments(const fs::path& state_file) {
    std::vector<std::string> args{"--size", "320x240"};
    std::ifstream in(state_file);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("#!", 0) == 0) {
            std::istringstream words(line.substr(2));
            for (std::string word; words >> word;) args.push_back(word);
        }
    return args;
}

bool updating() {
    const char* update = std::getenv("SHADELAB_UPDATE_GOLDENS");
    return update && std::string(update) == "1";
}

}  // namespace

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesTheReviewedImage) {
    const std::string name = GetParam();
    const fs::path state_file = kGoldenDir / (name + ".state");
    const fs::path golden_file = kGoldenDir / (name + ".png");
    const fs::path output_dir = SHADELAB_GOLDEN_OUTPUT;
    fs::create_directories(output_dir);
    const fs::path actual_file = output_dir / (name + ".actual.png");

    std::vector<std::string> args = extra_arguments(state_file);
    for (const std::string& a : {std::string("--state"), state_file.string(), std::string("--out"), actual_file.string()})
        args.push_back(a);
    std::vector<std::string> errors;
    const RenderOptions options = parse_render_options(args, errors);
    ASSERT_TRUE(errors.empty()) << errors.front();
    ASSERT_EQ(render_to_files(options), kExitOk);
    const auto actual = read_png(actual_file);
    ASSERT_TRUE(actual) << "cannot read " << actual_file;

    if (updating()) {
        ASSERT_FALSE(write_png(golden_file, *actual));
        std::cout << "updated " << golden_file << "\n";
        return;
    }
    const auto expected = read_png(golden_file);
    ASSERT_TRUE(expected) << "no golden image " << golden_file << ": run ./lab update-goldens and review it";

    const test::ImageComparison c = test::compare_images(*expected, *actual, kTolerance);
    ASSERT_TRUE(c.same_size) << "size " << actual->width << "x" << actual->height << " differs from the golden's "
                             << expected->width << "x" << expected->height;
    const int budget = int(kBudget * actual->width * actual->height);
    if (c.differing_pixels > budget) {
        write_png(output_dir / (name + ".diff.png"), c.diff);
        write_png(output_dir / (name + ".side-by-side.png"), test::side_by_side(*expected, *actual, c.diff));
    }
    EXPECT_LE(c.differing_pixels, budget)
        << c.differing_pixels << " pixels differ by more than " << kTolerance << "/255 (largest "
        << c.largest_difference << "); see " << (output_dir / (name + ".side-by-side.png"));
}

INSTANTIATE_TEST_SUITE_P(Goldens, Golden, ::testing::ValuesIn(golden_names()),
                         [](const ::testing::TestParamInfo<std::string>& golden) { return golden.param; });
