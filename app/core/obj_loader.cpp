// Wavefront OBJ parsing in one pass over the lines: face indices are resolved as they come, each
// distinct (position, texture coordinates, normal) triple becomes one vertex; then normals for the
// corners that had none, a fit into the unit sphere, and tangent frames where every corner had a vt.
#include "core/obj_loader.h"

#include "core/message_text.h"
#include "core/read_file.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>

namespace shadelab {

namespace {

constexpr std::string_view kKeywords = "accepted: v, vt, vn, f; ignored: o, g, s, usemtl, mtllib, l, p";
constexpr std::string_view kCornerForms = "v, v/vt, v//vn or v/vt/vn, with whole-number indices";

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

void split_words(std::string_view s, std::vector<std::string_view>& words) {
    words.clear();
    while (true) {
        s = trim(s);
        if (s.empty()) return;
        std::size_t end = 0;
        while (end < s.size() && !is_space(s[end])) ++end;
        words.push_back(s.substr(0, end));
        s.remove_prefix(end);
    }
}

// A decimal number as std::from_chars reads it, with an optional leading '+'. A magnitude too
// large for a double gives +-infinity (rejected later as not finite), one too small gives 0.
std::optional<double> parse_number(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty() || s.front() == '+') return std::nullopt;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (end != s.data() + s.size()) return std::nullopt;
    if (ec == std::errc::result_out_of_range) {
        const std::size_t e = s.find_first_of("eE");
        if (e != std::string_view::npos && s.substr(e + 1).starts_with('-')) return 0.0;
        return s.front() == '-' ? -HUGE_VAL : HUGE_VAL;
    }
    return ec == std::errc() ? std::optional<double>(value) : std::nullopt;
}

// A whole number; one too large for long long is clamped (and then out of range as an index).
std::optional<long long> parse_index(std::string_view s) {
    long long value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || end != s.data() + s.size()) return std::nullopt;
    if (ec == std::errc::result_out_of_range) return s.front() == '-' ? LLONG_MIN : LLONG_MAX;
    return value;
}

struct Corner {
    std::size_t position;
    std::optional<std::size_t> texcoord;
    std::optional<std::size_t> normal;
};

class ObjParser {
public:
    explicit ObjParser(const std::string& file) : file_(escape_controls(file)) {}
    void parse_line(std::string_view line, std::size_t number);
    ObjLoadResult finish();

private:
    void error(const std::string& what);
    bool parse_numbers();
    bool all_finite(std::size_t count) const;
    void parse_position();
    void parse_normal();
    void parse_texcoord();
    void parse_face();
    std::optional<Corner> parse_corner(std::string_view text);
    std::optional<std::size_t> resolve(std::string_view text, std::size_t count, const char* kind);
    unsigned vertex_for(const Corner& corner);

    std::string file_;
    std::size_t line_ = 0;
    std::vector<std::string_view> words_;  // of the current line; words_[0] is the keyword
    std::string_view arguments_;           // the current line after its keyword
    std::vector<double> numbers_;          // the current line's arguments, when all are numbers
    std::vector<std::string> errors_;
    std::size_t error_count_ = 0;
    std::vector<glm::vec3> positions_;  // as read from 'v' lines
    std::vector<glm::vec3> normals_;    // as read from 'vn' lines, normalised
    std::vector<glm::vec2> texcoords_;  // as read from 'vt' lines (u, v; a w is not used)
    std::size_t face_lines_ = 0;
    Mesh mesh_;
    std::vector<bool> has_normal_;  // per mesh vertex: its normal came from the file
    bool every_corner_has_texcoord_ = true;
    // (position, texcoord + 1, normal + 1) -> vertex, 0 for none
    std::map<std::tuple<std::size_t, std::size_t, std::size_t>, unsigned> vertex_of_;
    std::vector<Corner> corners_;  // of the current face
};

void ObjParser::error(const std::string& what) {
    if (++error_count_ <= kMaxObjErrors) {
        errors_.push_back(file_ + ":" + std::to_string(line_) + ": " + what);
    }
}

void ObjParser::parse_line(std::string_view line, std::size_t number) {
    line_ = number;
    line = line.substr(0, line.find('#'));
    split_words(line, words_);
    if (words_.empty()) return;
    const std::string_view keyword = words_[0];
    const auto keyword_start = static_cast<std::size_t>(keyword.data() - line.data());
    arguments_ = trim(line.substr(keyword_start + keyword.size()));
    if (keyword == "v") {
        parse_position();
    } else if (keyword == "vn") {
        parse_normal();
    } else if (keyword == "f") {
        parse_face();
    } else if (keyword == "vt") {
        parse_texcoord();
    } else if (keyword != "o" && keyword != "g" && keyword != "s" && keyword != "usemtl" && keyword != "mtllib" &&
               keyword != "l" && keyword != "p") {
        error("unknown keyword " + in_quotes(keyword) + " (" + std::string(kKeywords) + ")");
    }
}

// Reads the current line's arguments into numbers_; false if any of them is not a number.
bool ObjParser::parse_numbers() {
    numbers_.clear();
    for (std::size_t i = 1; i < words_.size(); ++i) {
        const std::optional<double> value = parse_number(words_[i]);
        if (!value) return false;
        numbers_.push_back(*value);
    }
    return true;
}

// Whether the first `count` numbers are finite as floats.
bool ObjParser::all_finite(std::size_t count) const {
    for (std::size_t i = 0; i < count; ++i) {
        if (!std::isfinite(static_cast<float>(numbers_[i]))) return false;
    }
    return true;
}

// An invalid 'v' or 'vn' line still takes its number, so that later indices keep naming the
// lines they name in the file, and one bad line gives one error.
void ObjParser::parse_position() {
    glm::vec3& p = positions_.emplace_back(0.0f);
    // x y z, then optionally w or a vertex colour r g b, which are not used.
    if (!parse_numbers() || numbers_.size() < 3 || numbers_.size() > 7) {
        error("'v' needs 3 numbers, got " + in_quotes(arguments_) + " (x y z, optionally followed by w or r g b)");
    } else if (!all_finite(3)) {
        error("'v' coordinates must be finite, got " + in_quotes(arguments_) + " (x y z)");
    } else {
        p = glm::vec3(numbers_[0], numbers_[1], numbers_[2]);
    }
}

void ObjParser::parse_normal() {
    glm::vec3& n = normals_.emplace_back(0.0f, 0.0f, 1.0f);
    if (!parse_numbers() || numbers_.size() != 3) {
        error("'vn' needs 3 numbers, got " + in_quotes(arguments_) + " (x y z)");
    } else if (!all_finite(3)) {
        error("'vn' components must be finite, got " + in_quotes(arguments_) + " (x y z)");
    } else {
        const glm::dvec3 given(numbers_[0], numbers_[1], numbers_[2]);  // double: no overflow
        const double length = glm::length(given);
        if (length > 0.0) {
            n = glm::vec3(given / length);
        } else {
            error("'vn' " + in_quotes(arguments_) + " has no direction (a normal needs x y z, not all zero)");
        }
    }
}

void ObjParser::parse_texcoord() {
    glm::vec2& t = texcoords_.emplace_back(0.0f);
    if (!parse_numbers() || numbers_.empty() || numbers_.size() > 3) {
        error("'vt' needs 1 to 3 numbers, got " + in_quotes(arguments_) + " (u, optionally v and w)");
    } else if (!all_finite(numbers_.size())) {
        error("'vt' coordinates must be finite, got " + in_quotes(arguments_) + " (u, optionally v and w)");
    } else {
        t = glm::vec2(numbers_[0], numbers_.size() > 1 ? numbers_[1] : 0.0);
    }
}

void ObjParser::parse_face() {
    ++face_lines_;
    const std::size_t count = words_.size() - 1;
    if (count < 3) {
        error("'f' needs at least 3 corners, got " + std::to_string(count) +
              " (e.g. 'f 1 2 3'; polygons with more corners are split into triangles)");
        return;
    }
    corners_.clear();
    for (std::size_t i = 1; i < words_.size(); ++i) {
        const std::optional<Corner> corner = parse_corner(words_[i]);
        if (!corner) return;  // the error is reported; skip the face
        corners_.push_back(*corner);
    }
    const unsigned first = vertex_for(corners_[0]);
    unsigned previous = vertex_for(corners_[1]);
    for (std::size_t i = 2; i < corners_.size(); ++i) {
        const unsigned next = vertex_for(corners_[i]);
        mesh_.triangles.emplace_back(first, previous, next);
        previous = next;
    }
}

std::optional<Corner> ObjParser::parse_corner(std::string_view text) {
    // Up to three fields separated by '/': position, texture coordinate, normal.
    const auto slashes = std::count(text.begin(), text.end(), '/');
    const std::size_t first_slash = text.find('/');
    const std::string_view position_field = text.substr(0, first_slash);
    std::string_view texcoord_field, normal_field;
    if (first_slash != std::string_view::npos) {
        const std::string_view rest = text.substr(first_slash + 1);
        const std::size_t second_slash = rest.find('/');
        texcoord_field = rest.substr(0, second_slash);
        if (second_slash != std::string_view::npos) normal_field = rest.substr(second_slash + 1);
    }
    if (position_field.empty() || slashes > 2 || (slashes == 1 && texcoord_field.empty()) ||
        (slashes == 2 && normal_field.empty())) {
        error("face corner " + in_quotes(text) + " is malformed (" + std::string(kCornerForms) + ")");
        return std::nullopt;
    }
    const std::optional<std::size_t> position = resolve(position_field, positions_.size(), "v");
    if (!position) return std::nullopt;
    Corner corner{*position, std::nullopt, std::nullopt};
    if (!texcoord_field.empty()) {
        corner.texcoord = resolve(texcoord_field, texcoords_.size(), "vt");
        if (!corner.texcoord) return std::nullopt;
    }
    if (!normal_field.empty()) {
        corner.normal = resolve(normal_field, normals_.size(), "vn");
        if (!corner.normal) return std::nullopt;
    }
    return corner;
}

// The 0-based element that an OBJ index names among the `count` elements of `kind` defined so far:
// 1 is the first, -1 the last.
std::optional<std::size_t> ObjParser::resolve(std::string_view text, std::size_t count, const char* kind) {
    const std::optional<long long> index = parse_index(text);
    if (!index) {
        error(std::string("'") + kind + "' index " + in_quotes(text) + " is not a whole number (" +
              std::string(kCornerForms) + ")");
        return std::nullopt;
    }
    if (*index == 0) {
        error("index 0 is invalid: OBJ indices start at 1 (or are negative)");
        return std::nullopt;
    }
    const auto as_unsigned = static_cast<unsigned long long>(*index);
    const unsigned long long magnitude = *index > 0 ? as_unsigned : 0ull - as_unsigned;
    if (magnitude > count) {
        const std::string name = std::string("'") + kind + "'";
        const std::string n = std::to_string(count);
        const std::string defined = count == 0 ? "no " + name + " line comes before it"
                                    : count == 1
                                        ? "1 " + name + " line comes before it (accepted: 1, or -1 counting back)"
                                        : n + " " + name + " lines come before it (accepted: 1 to " + n +
                                              ", or -1 to -" + n + " counting back)";
        error(name + " index " + std::to_string(*index) + " is out of range: " + defined);
        return std::nullopt;
    }
    return *index > 0 ? magnitude - 1 : count - magnitude;
}

unsigned ObjParser::vertex_for(const Corner& corner) {
    const auto one_based = [](std::optional<std::size_t> index) { return index ? *index + 1 : 0; };
    const auto key = std::tuple(corner.position, one_based(corner.texcoord), one_based(corner.normal));
    const auto [it, inserted] = vertex_of_.try_emplace(key, static_cast<unsigned>(mesh_.positions.size()));
    if (inserted) {
        mesh_.positions.push_back(positions_[corner.position]);
        mesh_.normals.push_back(corner.normal ? normals_[*corner.normal] : glm::vec3(0.0f));
        mesh_.texcoords.push_back(corner.texcoord ? texcoords_[*corner.texcoord] : glm::vec2(0.0f));
        has_normal_.push_back(corner.normal.has_value());
        every_corner_has_texcoord_ = every_corner_has_texcoord_ && corner.texcoord.has_value();
    }
    return it->second;
}

ObjLoadResult ObjParser::finish() {
    if (face_lines_ == 0 && ++error_count_ <= kMaxObjErrors)  // within the cap, as every other error
        errors_.push_back(file_ + ": no faces (an OBJ mesh needs 'f' lines, e.g. 'f 1 2 3')");
    if (error_count_ > errors_.size()) {
        errors_.push_back(file_ + ": ... and " + std::to_string(error_count_ - errors_.size()) + " more errors");
    }
    if (!errors_.empty()) return {std::nullopt, std::move(errors_)};
    fit_unit_sphere(mesh_);  // first, so that the cross products below cannot overflow
    if (std::find(has_normal_.begin(), has_normal_.end(), false) != has_normal_.end()) {
        Mesh weighted{mesh_.positions, {}, mesh_.triangles};
        compute_area_weighted_normals(weighted);
        for (std::size_t i = 0; i < has_normal_.size(); ++i) {
            if (!has_normal_[i]) mesh_.normals[i] = weighted.normals[i];
        }
    }
    if (every_corner_has_texcoord_) {
        compute_uv_tangents(mesh_);
    } else {
        mesh_.texcoords.clear();
    }
    return {std::move(mesh_), {}};
}

}  // namespace

ObjLoadResult parse_obj(std::string_view text, const std::string& file_name_for_errors) {
    ObjParser parser(file_name_for_errors);
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte order mark
    std::size_t number = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        parser.parse_line(text.substr(0, end), ++number);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    }
    return parser.finish();
}

ObjLoadResult load_obj(const std::filesystem::path& path) {
    std::string error;
    const auto text = read_input_file(path, kObjFile, error);
    if (!text) return {std::nullopt, {error}};
    return parse_obj(*text, path.string());
}

}  // namespace shadelab
