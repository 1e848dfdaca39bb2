// The shared golden comparison (see golden_support.h).
#include "golden/golden_support.h"

#include "core/png_io.h"
#include "golden/image_compare.h"

#include <cstdlib>
#include <sstream>

namespace shadelab::test {

namespace fs = std::filesystem;

fs::path golden_directory() { return fs::path(SHADELAB_SOURCE_DIR) / "tests" / "golden"; }

bool updating_goldens() {
    const char* update = std::getenv("SHADELAB_UPDATE_GOLDENS");
    return update && std::string(update) == "1";
}

std::string compare_with_golden(const fs::path& golden_file, const Image& actual, const fs::path& output_dir,
                                const std::string& name) {
    const auto expected = read_png(golden_file);
    if (!expected) return "no golden image " + golden_file.string() + ": run ./lab update-goldens and review it";

    std::ostringstream problem;
    const ImageComparison c = compare_images(*expected, actual, kGoldenTolerance);
    if (!c.same_size) {
        problem << "size " << actual.width << "x" << actual.height << " differs from the golden's " << expected->width
                << "x" << expected->height << " (" << golden_file.string() << ")";
        return problem.str();
    }
    const int budget = int(kGoldenBudget * actual.width * actual.height);
    if (c.differing_pixels <= budget) return {};
    const fs::path side_by_side_file = output_dir / (name + ".side-by-side.png");
    write_png(output_dir / (name + ".diff.png"), c.diff);
    write_png(side_by_side_file, side_by_side(*expected, actual, c.diff));
    problem << c.differing_pixels << " pixels differ by more than " << kGoldenTolerance << "/255 (largest "
            << c.largest_difference << ", budget " << budget << ") from " << golden_file.string() << "; see "
            << side_by_side_file.string();
    return problem.str();
}

}  // namespace shadelab::test
