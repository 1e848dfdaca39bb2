#include "lessons/step_parser.h"

#include "core/code_tags.h"
#include "core/message_text.h"
#include "core/params.h"
#include "lessons/check_parser.h"
#include "lessons/step_state_parser.h"
#include "lessons/suggest.h"

#include <algorithm>

namespace shadelab {

namespace {

// What a list of names (a step's highlight, its code.highlight) names, for its messages.
struct NameList {
    std::string field;               // "highlight"
    std::string noun;                // "parameter name"
    std::string unknown;             // "unknown parameter"
    std::vector<std::string> names;  // the accepted ones
    std::string accepted;            // what follows the suggestion in a message
};

std::vector<std::string> parse_names(const toml::node& node, const std::string& step, const NameList& kind,
                                     ErrorList& errors) {
    std::vector<std::string> names;
    const auto* list = node.as_array();
    if (!list) {
        report_type(node, kind.field, "a list of " + kind.noun + "s", "in " + step, errors);
        return names;
    }
    for (const toml::node& element : *list) {
        const auto* name = element.as_string();
        if (!name)
            errors.add(element.source(),
                       step + " " + kind.field + ": expected a " + kind.noun + " (got " + type_phrase(element) + ")");
        else if (std::find(kind.names.begin(), kind.names.end(), name->get()) == kind.names.end())
            errors.add(element.source(), step + " " + kind.field + ": " + kind.unknown + " " + in_quotes(name->get()) +
                                             " (" + key_suggestion(name->get(), kind.names) + kind.accepted + ")");
        else names.push_back(name->get());
    }
    return names;
}

std::vector<std::string> parse_highlight(const toml::node& node, const std::string& step, ErrorList& errors) {
    return parse_names(node, step,
                       {"highlight", "parameter name", "unknown parameter", param_names(),
                        "see `shadelab params` for the accepted names"},
                       errors);
}

// code.highlight: tags of the code pane's lines (core/code_tags.h).
std::vector<std::string> parse_code_highlight(const toml::node& node, const std::string& step, ErrorList& errors) {
    const auto* code = node.as_table();
    if (!code) {
        report_type(node, "code", "a table (code.highlight = [...])", "in " + step, errors);
        return {};
    }
    check_fields(*code, {"highlight"}, "in " + step + " code", errors);
    const toml::node* highlight = code->get("highlight");
    if (!highlight) return {};
    const std::vector<std::string> tags = code_tag_names();
    return parse_names(*highlight, step,
                       {"code.highlight", "code tag", "unknown code tag", tags, "accepted: " + comma_list(tags)},
                       errors);
}

// Also sets scratch's pick, checking its range through the parameter table.
std::optional<glm::vec3> parse_pick(const toml::node& node, const std::string& step, LabState& scratch,
                                    ErrorList& errors) {
    const auto reject = [&](const std::string& problem) -> std::optional<glm::vec3> {
        errors.add(node.source(), "field 'pick' in " + step +
                                      " must be 3 finite numbers [x, y, z] in object coordinates (" + problem + ")");
        return std::nullopt;
    };
    const auto* list = node.as_array();
    if (!list) return reject("got " + type_phrase(node));
    if (list->size() != 3) return reject("got " + std::to_string(list->size()) + " values");
    glm::vec3 pick{0.0f};
    for (std::size_t i = 0; i < 3; ++i) {
        const toml::node& element = *list->get(i);
        const auto value = finite_float(element);
        if (!value)
            return reject("value " + std::to_string(i + 1) + " is " +
                          (element.is_number() ? *scalar_text(element) : type_phrase(element)));
        pick[static_cast<glm::length_t>(i)] = *value;
    }
    const std::string position = format_float(pick.x) + "," + format_float(pick.y) + "," + format_float(pick.z);
    if (auto error = apply_assignment(scratch, "pick.position=" + position)) {
        errors.add(node.source(), step + " pick: " + *error);
        return std::nullopt;
    }
    scratch.pick.active = true;
    return pick;
}

}  // namespace

Step parse_step(const toml::table& table, std::size_t step_number, const std::filesystem::path& lesson_file,
                ErrorList& errors) {
    const std::string step = "step " + std::to_string(step_number);
    const std::string where = "in " + step;
    check_fields(table, {"title", "text", "teacher_notes", "highlight", "code", "pick", "state", "check", "claim"},
                 where, errors);
    Step s;
    s.title = string_field(table, "title", true, where, errors).value_or("");
    s.text = string_field(table, "text", true, where, errors).value_or("");
    s.teacher_notes = string_field(table, "teacher_notes", false, where, errors).value_or("");
    if (const toml::node* highlight = table.get("highlight")) s.highlight = parse_highlight(*highlight, step, errors);
    if (const toml::node* code = table.get("code")) s.code_highlight = parse_code_highlight(*code, step, errors);

    LabState scratch;
    if (const toml::node* state = table.get("state")) {
        if (const auto* state_table = state->as_table())
            s.state = parse_step_state(*state_table, step, lesson_file, scratch, errors);
        else report_type(*state, "state", "a table ([step.state])", where, errors);
    }
    if (const toml::node* pick = table.get("pick")) s.pick = parse_pick(*pick, step, scratch, errors);
    const toml::node& state_at = table.contains("state") ? *table.get("state") : table;
    for (const std::string& problem : validate(scratch)) errors.add(state_at.source(), step + " state: " + problem);

    if (const toml::node* check = table.get("check")) {
        if (const auto* check_table = check->as_table()) s.check = parse_check(*check_table, step_number, errors);
        else report_type(*check, "check", "a table ([step.check])", where, errors);
    }
    if (const toml::node* claims = table.get("claim")) s.claims = parse_claims(*claims, step_number, errors);
    return s;
}

}  // namespace shadelab
