// A folder of this harness's own, made once per process under the system's temporary folder and
// removed when the process ends normally, where inputs become files for the loaders that read
// files (and the files those name).
#pragma once
#include "support/temp_folder.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace shadelab::fuzz {

inline const TempFolder& fuzz_temp_folder() {
    static const TempFolder folder;
    return folder;
}

inline const std::filesystem::path& fuzz_folder() { return fuzz_temp_folder().path(); }

// Writes text to NAME in the folder (creating its folders) and returns its path.
inline std::filesystem::path fuzz_file(const std::string& name, std::string_view text) {
    return fuzz_temp_folder().write(name, text);
}

// A small model a lesson or script may name: models/cube.obj.
constexpr std::string_view kCubeObj =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

}  // namespace shadelab::fuzz
