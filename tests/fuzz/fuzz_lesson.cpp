// Lessons (lessons/lesson_parser.h), whole, through the public loader as `check-lesson`, the
// window and `render --lesson` read them: any file gives a lesson or messages, never a crash, and
// every message is one safe line; a lesson that loads can be played: each step gives a state that
// validates, and each check can be evaluated (each task on that state, each question's answers).
#include "fuzz_check.h"
#include "fuzz_folder.h"
#include "lessons/check.h"
#include "lessons/lesson_parser.h"
#include "core/params.h"

using namespace shadelab;
using namespace shadelab::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path model = fuzz_file("models/cube.obj", kCubeObj);
    const LessonLoadResult loaded = load_lesson(fuzz_file("lesson.toml", as_text(data, size)));
    require_messages(loaded.errors);
    require(loaded.lesson.has_value() != !loaded.errors.empty(), "a lesson, or the reasons why not");
    if (!loaded.lesson) return 0;
    const Lesson& lesson = *loaded.lesson;
    for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
        const LabState state = apply_step(LabState{}, lesson, i);
        require(validate(state).empty(), "a loaded lesson's steps give valid states", lesson.steps[i].title);
        const Step& step = lesson.steps[i];
        if (!step.check) continue;
        if (const auto* task = std::get_if<Task>(&*step.check)) evaluate_task(*task, state, PickReadouts{});
        if (const auto* question = std::get_if<Question>(&*step.check))
            for (std::size_t a = 0; a < question->answers.size(); ++a) evaluate_question(*question, a);
    }
    return 0;
}
