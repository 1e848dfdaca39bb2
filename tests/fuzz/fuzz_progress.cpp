// Progress files (lessons/progress.h): any text gives the valid entries and one safe line for each
// problem, never a crash; what was kept is written back (progress_text) and reads back exactly,
// without a problem.
#include "fuzz_check.h"
#include "lessons/progress.h"

using namespace shadelab;
using namespace shadelab::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const ProgressLoadResult read = read_progress_text(as_text(data, size), "progress.toml");
    require_messages(read.problems);
    require(!read.file_unusable || read.progress.lessons.empty(), "an unusable file keeps nothing");
    const std::string text = progress_text(read.progress);
    const ProgressLoadResult again = read_progress_text(text, "saved.toml");
    require(again.problems.empty(), "saved progress reads back without a problem", text);
    require(again.progress == read.progress, "saved progress reads back exactly", text);
    return 0;
}
