// What every golden test shares: the tolerance and budget, the update switch, and the comparison of
// one rendered image with its reviewed golden (writing NAME.diff.png and NAME.side-by-side.png
// into the output folder when they differ too much).
#pragma once
#include "core/image.h"

#include <filesystem>
#include <string>

namespace shadelab::test {

constexpr int kGoldenTolerance = 3;      // per channel, 0..255
constexpr double kGoldenBudget = 0.001;  // fraction of pixels allowed to exceed it

// tests/golden in the source tree.
std::filesystem::path golden_directory();

// SHADELAB_UPDATE_GOLDENS=1: the tests write their renders as the new goldens instead of comparing.
bool updating_goldens();

// Empty when actual matches golden_file within the tolerance and budget; otherwise what is wrong
// (no golden, another size, too many differing pixels), naming the files to look at. On too many
// differing pixels it writes output_dir/NAME.diff.png and output_dir/NAME.side-by-side.png.
std::string compare_with_golden(const std::filesystem::path& golden_file, const Image& actual,
                                const std::filesystem::path& output_dir, const std::string& name);

}  // namespace shadelab::test
