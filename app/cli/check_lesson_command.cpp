#include "cli/check_lesson_command.h"

#include "cli/exit_codes.h"
#include "lessons/lesson_parser.h"

#include <iostream>

namespace shadelab {

int run_check_lesson_command(const std::vector<std::string>& files) {
    if (files.empty()) {
        std::cerr << "shadelab check-lesson: name at least one lesson file (.toml)\n";
        return kExitBadInput;
    }
    bool all_good = true;
    for (const std::string& file : files) {
        const LessonLoadResult result = load_lesson(file);
        if (result.lesson) {
            std::cout << file << ": ok, " << result.lesson->steps.size() << " steps (" << result.lesson->title << ")\n";
            continue;
        }
        all_good = false;
        for (const std::string& error : result.errors) std::cerr << error << "\n";
    }
    return all_good ? kExitOk : kExitBadInput;
}

}  // namespace shadelab
