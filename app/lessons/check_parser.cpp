#include "lessons/check_parser.h"

#include "core/message_text.h"
#include "core/params.h"
#include "lessons/check_keys.h"

#include <algorithm>

namespace shadelab {

namespace {

// The tables of an array-of-tables field, or nullopt (reported) when it is missing, empty or not one.
std::optional<std::vector<const toml::table*>> table_list(const toml::table& table, std::string_view name,
                                                          const std::string& header, const std::string& where,
                                                          ErrorList& errors) {
    const toml::node* node = table.get(name);
    const auto* list = node ? node->as_array() : nullptr;
    if (!node || (list && list->empty())) {
        errors.add(node ? node->source() : table.source(), "missing field '" + std::string(name) + "' " + where +
                                                               " (expected at least one " + header + " table)");
        return std::nullopt;
    }
    if (!list || !list->is_array_of_tables()) {
        report_type(*node, name, "a list of " + header + " tables", where, errors);
        return std::nullopt;
    }
    std::vector<const toml::table*> tables;
    for (const toml::node& element : *list) tables.push_back(element.as_table());
    return tables;
}

std::optional<float> number_field(const toml::table& table, std::string_view name, const std::string& where,
                                  ErrorList& errors) {
    const toml::node* node = table.get(name);
    if (!node) return std::nullopt;
    const auto value = finite_float(*node);
    if (!value) report_type(*node, name, "a finite number", where, errors);
    return value;
}

// The checks that depend on what the key is: a number for min/max, a value it accepts for equals
// (stored in its text form).
void fit_to_key(const CheckKey& key, const toml::table& table, const std::string& name, Requirement& r,
                ErrorList& errors) {
    const toml::node& key_node = *table.get("key");
    if ((table.contains("min") || table.contains("max")) && !key.is_number())
        errors.add(key_node.source(),
                   name + ": " + in_quotes(r.key) + " is not a number, so min/max do not apply (use equals)");
    else if ((r.min && *r.min > key.max()) || (r.max && *r.max < key.min()))
        errors.add(key_node.source(), name + " can never hold: " + in_quotes(r.key) + " lies in [" +
                                          format_float(key.min()) + ", " + format_float(key.max()) + "]");

    const toml::node* equals = table.get("equals");
    const auto text = equals ? scalar_text(*equals) : std::nullopt;
    if (!text) return;
    if (!key.allows_equals()) {
        errors.add(equals->source(),
                   name + ": " + in_quotes(r.key) + " is a number, so compare it with min and/or max, not equals");
        return;
    }
    r.equals = key.text_form(*text);
    if (!r.equals)
        errors.add(equals->source(), name + ": equals " + in_quotes(*text) + " is not accepted for " +
                                         in_quotes(r.key) + " (expected " + key.accepted() + ")");
}

std::optional<Requirement> parse_requirement(const toml::table& table, const std::string& name, ErrorList& errors) {
    const std::size_t errors_before = errors.count();
    const std::string where = "in " + name;
    check_fields(table, {"key", "min", "max", "equals"}, where, errors);
    Requirement r;
    r.min = number_field(table, "min", where, errors);
    r.max = number_field(table, "max", where, errors);
    const bool has_range = table.contains("min") || table.contains("max");
    const toml::node* equals = table.get("equals");
    if (equals && !scalar_text(*equals)) report_type(*equals, "equals", "a string, number or boolean", where, errors);
    if (!has_range && !equals && errors.count() == errors_before)  // not after a typo like `minn`
        errors.add(table.source(), name + " has no condition (expected min and/or max, or equals)");
    if (equals && has_range)
        errors.add(equals->source(),
                   name + " has equals together with min/max (expected min and/or max, or equals alone)");
    if (r.min && r.max && *r.min > *r.max)
        errors.add(table.get("min")->source(),
                   name + ": min (" + format_float(*r.min) + ") is greater than max (" + format_float(*r.max) + ")");

    if (const auto key_name = string_field(table, "key", true, where, errors)) {
        r.key = *key_name;
        if (const auto key = CheckKey::find(r.key)) fit_to_key(*key, table, name, r, errors);
        else
            errors.add(table.get("key")->source(), name + ": unknown key " + in_quotes(r.key) + " (" +
                                                       check_key_suggestion(r.key) +
                                                       "accepted: " + check_keys_accepted() + ")");
    }
    if (errors.count() != errors_before) return std::nullopt;
    return r;
}

std::optional<Check> parse_task(const toml::table& table, const std::string& step, ErrorList& errors) {
    const std::size_t errors_before = errors.count();
    const std::string where = "in the check of " + step;
    check_fields(table, {"type", "task", "success", "hint", "require"}, where, errors);
    Task task;
    task.task = string_field(table, "task", true, where, errors).value_or("");
    task.success = string_field(table, "success", false, where, errors).value_or("");
    task.hint = string_field(table, "hint", false, where, errors).value_or("");
    const auto requirements = table_list(table, "require", "[[step.check.require]]", where, errors);
    for (std::size_t i = 0; requirements && i < requirements->size(); ++i)
        if (auto r = parse_requirement(*(*requirements)[i], "requirement " + std::to_string(i + 1) + " of " + step,
                                       errors))
            task.requirements.push_back(std::move(*r));
    if (errors.count() != errors_before) return std::nullopt;
    return task;
}

std::optional<Answer> parse_answer(const toml::table& table, const std::string& where, ErrorList& errors) {
    const std::size_t errors_before = errors.count();
    check_fields(table, {"text", "correct", "explanation"}, where, errors);
    Answer answer;
    answer.text = string_field(table, "text", true, where, errors).value_or("");
    answer.explanation = string_field(table, "explanation", false, where, errors).value_or("");
    if (const toml::node* correct = table.get("correct")) {
        if (const auto* flag = correct->as_boolean()) answer.correct = flag->get();
        else report_type(*correct, "correct", "true or false", where, errors);
    }
    if (errors.count() != errors_before) return std::nullopt;
    return answer;
}

// type = "choice": a multiple-choice question.
std::optional<Check> parse_question(const toml::table& table, const std::string& step, ErrorList& errors) {
    const std::size_t errors_before = errors.count();
    const std::string where = "in the check of " + step;
    check_fields(table, {"type", "question", "answer"}, where, errors);
    Question question;
    question.question = string_field(table, "question", true, where, errors).value_or("");
    const auto answers = table_list(table, "answer", "[[step.check.answer]]", where, errors);
    for (std::size_t i = 0; answers && i < answers->size(); ++i)
        if (auto a = parse_answer(*(*answers)[i], "in answer " + std::to_string(i + 1) + " of " + step, errors))
            question.answers.push_back(std::move(*a));
    if (answers && answers->size() < 2)
        errors.add(table.source(), "the choice check of " + step + " needs at least 2 answers (got " +
                                       std::to_string(answers->size()) + ")");
    // Only once the answers are right, so a typo in `correct` is not reported twice.
    if (errors.count() == errors_before &&
        std::none_of(question.answers.begin(), question.answers.end(), [](const Answer& a) { return a.correct; }))
        errors.add(table.source(),
                   "the choice check of " + step + " has no correct answer (mark one with correct = true)");
    if (errors.count() != errors_before) return std::nullopt;
    return question;
}

}  // namespace

std::vector<Claim> parse_claims(const toml::node& node, std::size_t step_number, ErrorList& errors) {
    const std::string step = "step " + std::to_string(step_number);
    std::vector<Claim> claims;
    const auto* list = node.as_array();
    if (!list || !list->is_array_of_tables()) {
        report_type(node, "claim", "a list of [[step.claim]] tables", "in " + step, errors);
        return claims;
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
        const toml::table& table = *list->get(i)->as_table();
        if (auto r = parse_requirement(table, "claim " + std::to_string(i + 1) + " of " + step, errors))
            claims.push_back(Claim{std::move(*r), table.source().begin.line, table.source().begin.column});
    }
    return claims;
}

std::optional<Check> parse_check(const toml::table& table, std::size_t step_number, ErrorList& errors) {
    const std::string step = "step " + std::to_string(step_number);
    const std::string where = "in the check of " + step;
    if (!table.contains("type")) {
        errors.add(table.source(), "missing field 'type' " + where + " (accepted: task, choice)");
        return std::nullopt;
    }
    const auto type = string_field(table, "type", true, where, errors);
    if (type == "task") return parse_task(table, step, errors);
    if (type == "choice") return parse_question(table, step, errors);
    if (type)
        errors.add(table.get("type")->source(),
                   "unknown check type " + in_quotes(*type) + " " + where + " (accepted: task, choice)");
    return std::nullopt;
}

}  // namespace shadelab
