#include "lessons/toml_fields.h"

#include "core/message_text.h"
#include "core/params.h"
#include "lessons/suggest.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace shadelab {

ErrorList::ErrorList(const std::string& file) : file_(escape_controls(file)) {}

void ErrorList::add(const toml::source_region& at, std::string message) {
    entries_.push_back({std::max<toml::source_index>(at.begin.line, 1),
                        std::max<toml::source_index>(at.begin.column, 1), std::move(message)});
}

void ErrorList::add_at_start(std::string message) { entries_.push_back({1, 1, std::move(message)}); }

std::vector<std::string> ErrorList::sorted() const {
    std::vector<Entry> entries = entries_;
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    std::vector<std::string> lines;
    for (const Entry& e : entries)
        lines.push_back(file_ + ":" + std::to_string(e.line) + ":" + std::to_string(e.column) + ": " + e.message);
    return lines;
}

std::string type_phrase(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "a list";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::date: return "a date";
        case toml::node_type::time: return "a time";
        case toml::node_type::date_time: return "a date-time";
        case toml::node_type::none: break;
    }
    return "nothing";
}

void check_fields(const toml::table& table, std::initializer_list<std::string_view> accepted, const std::string& where,
                  ErrorList& errors) {
    const std::vector<std::string> names(accepted.begin(), accepted.end());
    const std::string list = comma_list(names);
    for (auto&& [key, node] : table)
        if (std::find(names.begin(), names.end(), key.str()) == names.end())
            errors.add(key.source(), "unknown field " + in_quotes(key.str()) + " " + where + " (" +
                                         did_you_mean(key.str(), names) + "accepted: " + list + ")");
}

void report_type(const toml::node& node, std::string_view name, std::string_view what, const std::string& where,
                 ErrorList& errors) {
    errors.add(node.source(), "field '" + std::string(name) + "' " + where + " must be " + std::string(what) +
                                  " (got " + type_phrase(node) + ")");
}

std::optional<std::string> string_field(const toml::table& table, std::string_view name, bool required,
                                        const std::string& where, ErrorList& errors) {
    const toml::node* node = table.get(name);
    if (!node) {
        if (required)
            errors.add(table.source(), "missing field '" + std::string(name) + "' " + where + " (expected a string)");
        return std::nullopt;
    }
    if (const auto* text = node->as_string()) return text->get();
    report_type(*node, name, "a string", where, errors);
    return std::nullopt;
}

std::optional<float> finite_float(const toml::node& node) {
    std::optional<float> value;
    if (const auto* integer = node.as_integer()) value = static_cast<float>(integer->get());
    if (const auto* number = node.as_floating_point()) value = static_cast<float>(number->get());
    if (value && !std::isfinite(*value)) return std::nullopt;
    return value;
}

std::optional<std::string> scalar_text(const toml::node& node) {
    if (const auto* text = node.as_string()) return text->get();
    if (const auto* integer = node.as_integer()) return std::to_string(integer->get());
    if (const auto* boolean = node.as_boolean()) return boolean->get() ? "true" : "false";
    if (const auto* number = node.as_floating_point()) {
        char buffer[32];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, number->get());  // shortest exact form
        return std::string(buffer, result.ptr);
    }
    return std::nullopt;
}

}  // namespace shadelab
