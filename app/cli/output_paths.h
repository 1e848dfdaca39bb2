// Refusing a command whose output would land on one of its inputs or on another of its outputs
// (--report and --out on the one path: the JSON would replace the PNG). Paths are compared as
// files: made absolute and canonical as far as they exist, so "a.png", "./a.png" and a link to it
// are one file, and so are two hard links.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab {

struct NamedPath {
    std::string name;  // how the message names it: "--out", "--state", "capture on line 4"
    std::filesystem::path path;
};

// Whether a and b name the same file (or the same place, for files that do not exist yet).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// One line in errors for each output that is the same file as an input or an earlier output:
// "--report 'a.png' is the same file as --out (each output needs a file of its own, and no input
// may be overwritten)".
void check_output_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs,
                        std::vector<std::string>& errors);

}  // namespace shadelab
