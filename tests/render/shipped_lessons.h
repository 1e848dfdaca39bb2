// The lessons in lessons/, for the tests that go over every step of every lesson.
#pragma once
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::test {

inline std::vector<std::string> shipped_lesson_files() {
    std::vector<std::string> files;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons"))
        if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// A lesson file's part of a test's name: its stem, each character but letters and digits an '_'.
inline std::string lesson_test_name(const std::string& file) {
    std::string name = std::filesystem::path(file).stem().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

}  // namespace shadelab::test
