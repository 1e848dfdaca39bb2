// The golden images: each tests/golden/NAME.state is rendered through the same path as
// `shadelab render --state NAME.state` and compared with tests/golden/NAME.png.
//
// A line "#! ARGS" in a state file adds command-line arguments (default size 320x240); the file
// after --lesson is relative to the repository.
// On a failure, tests/golden-output/ in the build folder receives NAME.actual.png,
// NAME.diff.png and NAME.side-by-side.png (expected | actual | diff).
// `./lab update-goldens` (SHADELAB_UPDATE_GOLDENS=1) writes the renders as the new goldens:
// look at every one before committing it.
#include "cli/exit_codes.h"
#include "cli/render_command.h"
#include "core/png_io.h"
#include "golden/golden_support.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

const fs::path kGoldenDir = test::golden_directory();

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
            for (std::string word; words >> word;)
                args.push_back(!args.empty() && args.back() == "--lesson"
                                   ? (fs::path(SHADELAB_SOURCE_DIR) / word).string()
                                   : word);
        }
    return args;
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
    for (const std::string& a :
         {std::string("--state"), state_file.string(), std::string("--out"), actual_file.string()})
        args.push_back(a);
    std::vector<std::string> errors;
    const RenderOptions options = parse_render_options(args, errors);
    ASSERT_TRUE(errors.empty()) << errors.front();
    ASSERT_EQ(render_to_files(options), kExitOk);
    const auto actual = read_png(actual_file);
    ASSERT_TRUE(actual) << "cannot read " << actual_file;

    if (test::updating_goldens()) {
        ASSERT_FALSE(write_png(golden_file, *actual));
        std::cout << "updated " << golden_file << "\n";
        return;
    }
    const std::string problem = test::compare_with_golden(golden_file, *actual, output_dir, name);
    EXPECT_TRUE(problem.empty()) << problem;
}

// Without state files there would be no test above to fail.
TEST(GoldenFiles, ThereAreStatesToRender) {
    EXPECT_FALSE(golden_names().empty()) << "no .state file in " << kGoldenDir;
}

INSTANTIATE_TEST_SUITE_P(Goldens, Golden, ::testing::ValuesIn(golden_names()),
                         [](const ::testing::TestParamInfo<std::string>& golden) { return golden.param; });
