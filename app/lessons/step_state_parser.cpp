#include "lessons/step_state_parser.h"

#include "core/message_text.h"
#include "core/params.h"
#include "lessons/lesson_paths.h"
#include "lessons/suggest.h"

#include <algorithm>
#include <map>

namespace shadelab {

namespace {

struct Leaf {
    std::string key;           // the full dotted name
    toml::source_region name;  // where the key starts on the value's line
    const toml::node* value;
};

// Every non-table value under table, with its full dotted name. path: the keys above table. The
// recursion is as deep as the tables, which parse_toml (toml_input.h) bounds before they exist.
void collect_leaves(const toml::table& table, std::vector<const toml::key*>& path, std::vector<Leaf>& leaves) {
    for (auto&& [key, node] : table) {
        path.push_back(&key);
        if (const auto* sub = node.as_table()) {
            collect_leaves(*sub, path, leaves);
        } else {
            // A dotted key (camera.eye = ...) starts at its first part; under [step.state.camera]
            // the parts in the header are on another line.
            std::string full;
            const toml::key* start = nullptr;
            for (const toml::key* part : path) {
                full += (full.empty() ? "" : ".") + std::string(part->str());
                if (!start && part->source().begin.line == key.source().begin.line) start = part;
            }
            leaves.push_back({std::move(full), start->source(), &node});
        }
        path.pop_back();
    }
}

bool before(const toml::source_position& a, const toml::source_position& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
}

// A scalar's text, or a list of numbers joined with commas ([0, 0, 3] -> "0,0,3").
std::optional<std::string> value_text(const toml::node& node) {
    const auto* list = node.as_array();
    if (!list) return scalar_text(node);
    std::string text;
    for (const toml::node& element : *list) {
        if (!element.is_number()) return std::nullopt;
        text += (text.empty() ? "" : ",") + *scalar_text(element);
    }
    return text;
}

}  // namespace

std::vector<Assignment> parse_step_state(const toml::table& table, const std::string& step_name,
                                         const std::filesystem::path& lesson_file, LabState& scratch,
                                         ErrorList& errors) {
    std::vector<const toml::key*> path;
    std::vector<Leaf> leaves;
    collect_leaves(table, path, leaves);
    std::stable_sort(leaves.begin(), leaves.end(), [](const Leaf& a, const Leaf& b) {
        return before(a.value->source().begin, b.value->source().begin);
    });

    const std::string where = step_name + " state: ";
    std::map<std::string, toml::source_index> first_line;
    std::vector<Assignment> assignments;
    for (const Leaf& leaf : leaves) {
        const auto [earlier, is_new] = first_line.emplace(leaf.key, leaf.value->source().begin.line);
        if (!is_new) {
            errors.add(leaf.name, where + in_quotes(leaf.key) + " is set twice (first on line " +
                                      std::to_string(earlier->second) + ")");
            continue;
        }
        if (!find_param(leaf.key)) {
            errors.add(leaf.name, where + "unknown key " + in_quotes(leaf.key) + " (" +
                                      key_suggestion(leaf.key, param_names()) +
                                      "see `shadelab params` for the accepted keys)");
            continue;
        }
        const auto text = value_text(*leaf.value);
        if (!text) {
            errors.add(leaf.value->source(), where + in_quotes(leaf.key) + " is " + type_phrase(*leaf.value) +
                                                 " (accepted: a string, number, boolean or list of numbers)");
            continue;
        }
        if (auto error = apply_assignment(scratch, leaf.key + "=" + *text)) {
            errors.add(leaf.value->source(), where + *error);
            continue;
        }
        if (leaf.key == "mesh")
            if (auto error = check_lesson_mesh(lesson_file, scratch.mesh)) {
                errors.add(leaf.value->source(), where + *error);
                continue;
            }
        assignments.push_back({leaf.key, *text});
    }
    return assignments;
}

}  // namespace shadelab
