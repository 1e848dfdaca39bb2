// The list of recent files (core/recent_files.h): any text gives at most kMaxRecentFiles absolute
// paths, never a crash; the list written back reads back exactly.
#include "core/recent_files.h"
#include "fuzz_check.h"

using namespace shadelab;
using namespace shadelab::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto files = recent_files_from_text(as_text(data, size));
    require(files.size() <= kMaxRecentFiles, "at most kMaxRecentFiles are kept");
    for (const auto& file : files) require(file.is_absolute(), "only absolute paths are kept", file.string());
    const std::string text = recent_files_text(files);
    require(recent_files_from_text(text) == files, "a written list reads back exactly", text);
    return 0;
}
