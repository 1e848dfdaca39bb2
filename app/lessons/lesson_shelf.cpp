#include "lessons/lesson_shelf.h"

#include "lessons/lesson_parser.h"
#include "lessons/progress.h"

#include <algorithm>

namespace shadelab {

namespace fs = std::filesystem;

std::vector<ShelfEntry> lessons_beside(const fs::path& lesson_file) {
    std::vector<fs::path> files;
    std::error_code error;
    for (fs::directory_iterator it(lesson_file.parent_path().empty() ? "." : lesson_file.parent_path(), error), end;
         !error && it != end; it.increment(error))
        if (it->path().extension() == ".toml" && it->is_regular_file(error)) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    std::vector<ShelfEntry> shelf;
    for (const fs::path& file : files)
        if (const LessonLoadResult loaded = load_lesson(file); loaded.lesson)
            shelf.push_back({file, loaded.lesson->title});
    return shelf;
}

std::size_t shelf_index(const std::vector<ShelfEntry>& shelf, const fs::path& file) {
    const std::string key = lesson_key(file);
    const auto found = std::find_if(shelf.begin(), shelf.end(),
                                    [&](const ShelfEntry& e) { return lesson_key(e.file) == key; });
    return std::size_t(found - shelf.begin());
}

}  // namespace shadelab
