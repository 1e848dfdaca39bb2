// The lessons beside one: every lesson file in its folder, in file-name order (01-…, 02-…), with
// its title, so the lesson pane can list them and offer the next one when a lesson ends.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab {

struct ShelfEntry {
    std::filesystem::path file;
    std::string title;
};

// Files that do not load as lessons are left out (check-lesson says why).
std::vector<ShelfEntry> lessons_beside(const std::filesystem::path& lesson_file);

// The index of file in shelf (compared as canonical paths), or shelf.size() when it is not there.
std::size_t shelf_index(const std::vector<ShelfEntry>& shelf, const std::filesystem::path& file);

}  // namespace shadelab
