#include "lessons/lesson_parser.h"

#include "core/read_file.h"

#include "lessons/step_parser.h"
#include "lessons/toml_fields.h"
#include "lessons/toml_input.h"

namespace shadelab {

LessonLoadResult load_lesson(const std::filesystem::path& file) {
    std::string error;
    const auto text = read_input_file(file, kLessonFile, error);
    if (!text) return {std::nullopt, {error}};
    return parse_lesson(*text, file);
}

LessonLoadResult parse_lesson(std::string_view text, const std::filesystem::path& file) {
    const std::string name = file.string();
    ErrorList errors(name);
    TomlParse parsed = parse_toml(text, name, kLessonFile);
    if (!parsed.table) {
        errors.add(toml::source_region{parsed.at, parsed.at, nullptr}, parsed.error);
        return {std::nullopt, errors.sorted()};
    }
    const toml::table& root = *parsed.table;

    const std::string where = "at the top of the lesson";
    check_fields(root, {"title", "summary", "step"}, where, errors);
    Lesson lesson;
    lesson.source = file;
    if (!root.contains("title")) errors.add_at_start("missing field 'title' " + where + " (expected a string)");
    lesson.title = string_field(root, "title", false, where, errors).value_or("");
    lesson.summary = string_field(root, "summary", false, where, errors).value_or("");

    const toml::node* steps = root.get("step");
    const auto* list = steps ? steps->as_array() : nullptr;
    if (!steps || (list && list->empty())) {
        errors.add_at_start("the lesson has no steps (expected at least one [[step]] table with a title and text)");
    } else if (!list || !list->is_array_of_tables()) {
        report_type(*steps, "step", "a list of [[step]] tables", where, errors);
    } else {
        for (std::size_t i = 0; i < list->size(); ++i)
            lesson.steps.push_back(parse_step(*list->get(i)->as_table(), i + 1, file, errors));
    }
    if (!errors.empty()) return {std::nullopt, errors.sorted()};
    return {std::move(lesson), {}};
}

}  // namespace shadelab
