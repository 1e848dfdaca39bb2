// Helpers shared by the parts of the lesson parser: an error list that prints
// "FILE:LINE:COLUMN: message" in the order of the file, and reading typed fields of a TOML table
// with a message for every unknown, missing or mistyped one. `where` phrases name the place:
// "at the top of the lesson", "in step 2", "in the check of step 2", "in requirement 1 of step 2".
#pragma once
#include <toml++/toml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

class ErrorList {
public:
    explicit ErrorList(const std::string& file);  // the file's name, its control bytes escaped
    void add(const toml::source_region& at, std::string message);
    void add_at_start(std::string message);  // for the file as a whole: line 1, column 1
    bool empty() const { return entries_.empty(); }
    std::size_t count() const { return entries_.size(); }
    // "FILE:LINE:COLUMN: message", sorted by line and column (stable for the same place).
    std::vector<std::string> sorted() const;

private:
    struct Entry {
        toml::source_index line, column;
        std::string message;
    };
    std::string file_;
    std::vector<Entry> entries_;
};

// "a string", "an integer", "a list", ...
std::string type_phrase(const toml::node& node);

// Reports each key of table not in accepted: "unknown field 'titel' in step 2 (did you mean
// 'title'? accepted: title, text)".
void check_fields(const toml::table& table, std::initializer_list<std::string_view> accepted, const std::string& where,
                  ErrorList& errors);

// Reports "field 'NAME' WHERE must be WHAT (got an integer)" at node.
void report_type(const toml::node& node, std::string_view name, std::string_view what, const std::string& where,
                 ErrorList& errors);

// The string field, or nullopt when it is absent or not a string (reported; absent only if required).
std::optional<std::string> string_field(const toml::table& table, std::string_view name, bool required,
                                        const std::string& where, ErrorList& errors);

// An integer or floating-point value as a float, or nullopt for any other type and for values that
// are not finite as a float (nan, inf, 1e300).
std::optional<float> finite_float(const toml::node& node);

// The text of a string, number or boolean ("true"/"false"; numbers in their shortest exact form);
// nullopt for any other type.
std::optional<std::string> scalar_text(const toml::node& node);

}  // namespace shadelab
