// Copies of the shader folder for the tests that break or replace a shader: the shipped shaders
// (or none) in a fresh temporary folder, with changed lines or files of the test's own.
#pragma once
#include "render/shader_program.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace shadelab::test {

// A fresh folder for this process; with copy_shipped, holding a copy of the shaders.
inline std::filesystem::path shader_folder(bool copy_shipped = true) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("shadelab-shaders-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    if (copy_shipped) fs::copy(find_shader_directory(), dir);
    else fs::create_directories(dir);
    return dir;
}

// The 1-based number of the first line of file containing needle, or 0.
inline int line_of(const std::filesystem::path& file, const std::string& needle) {
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (line.find(needle) != std::string::npos) return n;
    return 0;
}

// Replaces line `line` (1-based) of dir/file.
inline void replace_line(const std::filesystem::path& dir, const std::string& file, int line,
                         const std::string& replacement) {
    std::ifstream in(dir / file);
    std::string text, current;
    for (int n = 1; std::getline(in, current); ++n) text += (n == line ? replacement : current) + "\n";
    in.close();
    std::ofstream(dir / file) << text;
}

// A copy of the shaders with the first line of file that contains needle replaced.
inline std::filesystem::path shaders_with(const std::string& file, const std::string& needle,
                                          const std::string& replacement) {
    const std::filesystem::path dir = shader_folder();
    const int line = line_of(dir / file, needle);
    if (line > 0) replace_line(dir, file, line, replacement);
    return dir;
}

}  // namespace shadelab::test
