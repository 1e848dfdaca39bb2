#include "cli/script_parser.h"

#include "cli/lab_options.h"
#include "cli/script_expect.h"
#include "core/atomic_file.h"
#include "core/mesh.h"
#include "core/message_text.h"
#include "core/params.h"
#include "core/read_file.h"
#include "lessons/lesson_parser.h"
#include "lessons/lesson_paths.h"
#include "ui/keys.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

// The most frames one line may run (frame N, drag ... steps N, one a key): at about 16 ms a frame
// at the default size, a line takes under two seconds, so a one-line script ends soon.
constexpr int kMaxFrames = 100;

constexpr const char* kActions =
    "size, lesson, set, state, panel, click, drag, scroll, key, step, answer, frame, capture, expect";

std::vector<std::string> split_words(std::string_view text) {
    std::vector<std::string> words;
    std::istringstream in{std::string(text)};
    for (std::string word; in >> word;) words.push_back(word);
    return words;
}

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

std::optional<int> parse_count(const std::string& text, int max) {
    const auto n = parse_int(text);
    if (!n || *n < 1 || *n > max) return std::nullopt;
    return n;
}

// "tab", "shift+slash", "ctrl+q", "3": a key of ui/keys.h with its modifiers.
std::optional<KeyPress> parse_key(const std::string& name) {
    KeyPress press;
    std::string rest = lower(name);
    for (bool more = true; more;) {
        more = false;
        for (const auto& [prefix, flag] : {std::pair{"shift+", &press.shift}, std::pair{"ctrl+", &press.ctrl}})
            if (rest.rfind(prefix, 0) == 0 && rest.size() > std::string_view(prefix).size()) {
                *flag = true;
                rest = rest.substr(std::string_view(prefix).size());
                more = true;
            }
    }
    static const std::vector<std::pair<std::string, int>> named{
        {"tab", keys::kTab},   {"escape", keys::kEscape}, {"esc", keys::kEscape},    {"space", keys::kSpace},
        {"left", keys::kLeft}, {"right", keys::kRight},   {"pageup", keys::kPageUp}, {"pagedown", keys::kPageDown},
        {"f1", keys::kF1},     {"slash", keys::kSlash},
    };
    for (const auto& [word, code] : named)
        if (rest == word) {
            press.key = code;
            return press;
        }
    if (rest.size() == 1 && ((rest[0] >= 'a' && rest[0] <= 'z') || (rest[0] >= '0' && rest[0] <= '9'))) {
        press.key = keys::letter(rest[0]);
        return press;
    }
    return std::nullopt;
}

// Reads one script line's action; problems go to error (one message, without "FILE:LINE: ").
class LineParser {
public:
    LineParser(const fs::path& script, glm::ivec2 size, std::vector<std::string> words)
        : script_(script), size_(size), words_(std::move(words)) {}

    std::optional<ScriptAction> parse(std::string& error);

private:
    std::optional<ScriptAction> fail(std::string message) {
        error_ = std::move(message);
        return std::nullopt;
    }
    std::optional<glm::vec2> pixel(std::size_t at);
    std::optional<ScriptAction> lesson();
    std::optional<ScriptAction> set();
    std::optional<ScriptAction> state();
    std::optional<ScriptAction> click();
    std::optional<ScriptAction> drag();
    std::optional<ScriptAction> scroll();
    std::optional<ScriptAction> key();
    std::optional<ScriptAction> step();
    std::optional<ScriptAction> capture();
    fs::path relative(const std::string& path) const { return lesson_folder(script_) / path; }

    const fs::path& script_;
    glm::ivec2 size_;
    std::vector<std::string> words_;
    std::string error_;
};

std::optional<ScriptAction> LineParser::parse(std::string& error) {
    const std::string& action = words_[0];
    const std::size_t n = words_.size();
    std::optional<ScriptAction> result;
    if (action == "lesson") result = lesson();
    else if (action == "set") result = set();
    else if (action == "state") result = state();
    else if (action == "click") result = click();
    else if (action == "drag") result = drag();
    else if (action == "scroll") result = scroll();
    else if (action == "key") result = key();
    else if (action == "step") result = step();
    else if (action == "capture") result = capture();
    else if (action == "panel") {
        if (n == 2 && (words_[1] == "on" || words_[1] == "off")) result = ShowPanel{words_[1] == "on"};
        else fail("panel needs on or off");
    } else if (action == "answer") {
        if (n != 2) fail("answer needs one answer number (answer N, from 1)");
        else if (const auto a = parse_count(words_[1], 1000)) result = ChooseAnswer{std::size_t(*a - 1)};
        else fail("answer " + in_quotes(words_[1]) + " is not accepted: expected an answer number from 1");
    } else if (action == "frame") {
        if (n > 2) fail("frame takes at most one number (frame [N])");
        else if (n == 1) result = RunFrames{1};
        else if (const auto f = parse_count(words_[1], kMaxFrames)) result = RunFrames{*f};
        else
            fail("frame " + in_quotes(words_[1]) + " is not accepted: expected a number of frames from 1 to " +
                 std::to_string(kMaxFrames));
    } else if (action == "expect") {
        const std::vector<std::string> rest(words_.begin() + 1, words_.end());
        result = parse_expectation(rest, error_);
    } else if (action == "size") {
        fail("size must come before every other action (it sets the window before the first frame)");
    } else {
        fail("unknown action " + in_quotes(action) + " (accepted: " + kActions + ")");
    }
    error = error_;
    return result;
}

std::optional<glm::vec2> LineParser::pixel(std::size_t at) {
    const auto x = at + 1 < words_.size() ? parse_float(words_[at]) : std::nullopt;
    const auto y = at + 1 < words_.size() ? parse_float(words_[at + 1]) : std::nullopt;
    if (x && y && *x >= 0.0f && *y >= 0.0f && *x < float(size_.x) && *y < float(size_.y)) return glm::vec2(*x, *y);
    const std::string given = at + 1 < words_.size() ? in_quotes(words_[at] + " " + words_[at + 1]) : "(missing)";
    fail(words_[0] + ": pixel " + given + " is not accepted: expected X Y with 0 <= X < " + std::to_string(size_.x) +
         " and 0 <= Y < " + std::to_string(size_.y) + " (from the top-left corner)");
    return std::nullopt;
}

std::optional<ScriptAction> LineParser::lesson() {
    const std::size_t n = words_.size();
    if (n != 2 && !(n == 4 && words_[2] == "step"))
        return fail("lesson needs a file and optionally a step: lesson FILE [step N]");
    const auto step = n == 4 ? parse_count(words_[3], 100000) : std::optional<int>(1);
    if (!step)
        return fail("lesson step " + in_quotes(words_[3]) +
                    " is not accepted: expected a step number (1 is the first)");
    OpenLesson open{relative(words_[1]), std::size_t(*step - 1), {}};
    LessonLoadResult loaded = load_lesson(open.file);
    if (!loaded.lesson) {
        error_ = "lesson " + shown(words_[1]) + " cannot be used: ";
        for (std::size_t i = 0; i < loaded.errors.size(); ++i) error_ += (i ? "; " : "") + loaded.errors[i];
        return std::nullopt;
    }
    const std::size_t steps = loaded.lesson->steps.size();
    if (open.step >= steps)
        return fail("lesson step " + words_[3] + " is not accepted: " + shown(words_[1]) + " has steps 1 to " +
                    std::to_string(steps));
    open.lesson = std::move(*loaded.lesson);
    return open;
}

std::optional<ScriptAction> LineParser::set() {
    if (words_.size() < 2) return fail("set needs at least one KEY=VALUE (as --set takes it)");
    SetValues values;
    LabState scratch;
    for (std::size_t i = 1; i < words_.size(); ++i) {
        if (auto e = apply_assignment(scratch, words_[i])) return fail(*e);
        std::string assignment = words_[i];
        if (trim(std::string_view(assignment).substr(0, assignment.find('='))) == "mesh" &&
            !is_builtin_mesh(scratch.mesh)) {
            scratch.mesh = resolve_lesson_mesh(script_, scratch.mesh);  // an OBJ path starts at the script's folder
            std::error_code ignored;
            if (!fs::is_regular_file(scratch.mesh, ignored))
                return fail("mesh " + in_quotes(scratch.mesh) +
                            " is not a file (relative paths start at the script's folder)");
            assignment = "mesh=" + scratch.mesh;
        }
        values.assignments.push_back(assignment);
    }
    return values;
}

std::optional<ScriptAction> LineParser::state() {
    if (words_.size() != 2) return fail("state needs one file of KEY=VALUE lines (state FILE)");
    LoadState load{relative(words_[1]), {}};
    std::string error;
    const auto text = read_input_file(load.file, kStateFile, error);
    if (!text) return fail(error);
    LabState scratch;
    const auto errors = apply_state_text(scratch, *text, load.file.string());
    if (!errors.empty()) return fail(errors.front() + (errors.size() > 1 ? " (and more)" : ""));
    load.text = *text;
    return load;
}

std::optional<ScriptAction> LineParser::click() {
    const std::size_t n = words_.size();
    if (n != 3 && !(n == 4 && words_[3] == "right"))
        return fail("click needs a pixel and optionally right: click X Y [right]");
    const auto at = pixel(1);
    if (!at) return std::nullopt;
    return Click{*at, n == 4 ? MouseButton::Right : MouseButton::Left};
}

std::optional<ScriptAction> LineParser::drag() {
    constexpr const char* usage = "drag X1 Y1 X2 Y2 [right|shift] [steps N]";
    if (words_.size() < 5) return fail(std::string("drag needs two pixels: ") + usage);
    const auto from = pixel(1);
    const auto to = from ? pixel(3) : std::nullopt;
    if (!to) return std::nullopt;
    DragMouse d{*from, *to};
    for (std::size_t i = 5; i < words_.size(); ++i) {
        if (words_[i] == "right") {
            d.button = MouseButton::Right;
        } else if (words_[i] == "shift") {
            d.shift = true;
        } else if (words_[i] == "steps" && i + 1 < words_.size()) {
            const auto steps = parse_count(words_[++i], kMaxFrames);
            if (!steps)
                return fail("drag steps " + in_quotes(words_[i]) + " is not accepted: expected 1 to " +
                            std::to_string(kMaxFrames));
            d.steps = *steps;
        } else {
            return fail("drag: " + in_quotes(words_[i]) + " is not accepted (" + usage + ")");
        }
    }
    if (d.shift && d.button == MouseButton::Right) return fail("drag: right and shift exclude each other (both pan)");
    return d;
}

std::optional<ScriptAction> LineParser::scroll() {
    const std::size_t n = words_.size();
    if (n != 2 && !(n == 5 && words_[2] == "at")) return fail("scroll needs a number of notches: scroll N [at X Y]");
    const auto wheel = parse_float(words_[1]);
    if (!wheel || *wheel == 0.0f || std::abs(*wheel) > 100.0f)
        return fail("scroll " + in_quotes(words_[1]) +
                    " is not accepted: expected a number of notches, not 0, from -100 to 100");
    Scroll s{*wheel, std::nullopt};
    if (n == 5) {
        s.at = pixel(3);
        if (!s.at) return std::nullopt;
    }
    return s;
}

std::optional<ScriptAction> LineParser::key() {
    if (words_.size() < 2) return fail("key needs at least one key name");
    if (words_.size() - 1 > std::size_t(kMaxFrames))
        return fail("key: " + std::to_string(words_.size() - 1) + " keys on one line; at most " +
                    std::to_string(kMaxFrames) + " are accepted (each runs a frame)");
    PressKeys presses;
    for (std::size_t i = 1; i < words_.size(); ++i) {
        const auto press = parse_key(words_[i]);
        if (!press)
            return fail("key " + in_quotes(words_[i]) +
                        " is not accepted (accepted: a..z, 0..9, tab, escape, space, left, right, "
                        "pageup, pagedown, f1, slash, with shift+ or ctrl+ before them)");
        presses.keys.push_back(*press);
    }
    return presses;
}

std::optional<ScriptAction> LineParser::step() {
    if (words_.size() != 2) return fail("step needs one of next, previous, reset or a step number");
    const std::string& to = words_[1];
    if (to == "next") return StepTo{StepTo::Next, 0};
    if (to == "previous") return StepTo{StepTo::Previous, 0};
    if (to == "reset") return StepTo{StepTo::Reset, 0};
    if (const auto n = parse_count(to, 100000)) return StepTo{StepTo::Number, std::size_t(*n - 1)};
    return fail("step " + in_quotes(to) +
                " is not accepted (accepted: next, previous, reset, or a step number from 1)");
}

std::optional<ScriptAction> LineParser::capture() {
    if (words_.size() != 2) return fail("capture needs one file name (capture FILE.png)");
    const fs::path file = words_[1];
    if (file.extension() != ".png") return fail("capture " + in_quotes(words_[1]) + " must end in .png");
    const bool climbs = std::any_of(file.begin(), file.end(), [](const fs::path& part) { return part == ".."; });
    if (file.is_absolute() || climbs)
        return fail("capture " + in_quotes(words_[1]) +
                    " must be a path inside the output folder (--out-dir), without ..");
    if (auto unwritable = unwritable_name(file)) return fail("capture: " + *unwritable);
    return Capture{file};
}

}  // namespace

ScriptParseResult parse_script(std::string_view text, const fs::path& file) {
    ScriptParseResult result;
    Script script{file, {1280, 800}, {}};
    std::istringstream lines{std::string(text)};
    int line_number = 0;
    bool size_allowed = true;
    std::map<fs::path, int> captures;  // each capture's name, and its line
    for (std::string line; std::getline(lines, line);) {
        ++line_number;
        const std::string content(trim(std::string_view(line).substr(0, line.find('#'))));
        std::vector<std::string> words = split_words(content);
        if (words.empty()) continue;
        const std::string where = file.string() + ":" + std::to_string(line_number) + ": ";
        if (words[0] == "size" && size_allowed) {
            size_allowed = false;
            const auto size = words.size() == 2 ? parse_size(words[1]) : std::nullopt;
            if (size) script.size = *size;
            else
                result.errors.push_back(where + "size " + in_quotes(words.size() > 1 ? words[1] : "") +
                                        " is not accepted: expected WxH, each side from 1 to " +
                                        std::to_string(kMaxImageSide) + " (for example 1280x800)");
            continue;
        }
        size_allowed = false;
        std::string error;
        auto action = LineParser(file, script.size, std::move(words)).parse(error);
        if (const auto* capture = action ? std::get_if<Capture>(&*action) : nullptr) {
            const auto [first, is_new] = captures.emplace(capture->file.lexically_normal(), line_number);
            if (!is_new) {
                error = "capture " + in_quotes(capture->file.string()) + " is already written on line " +
                        std::to_string(first->second) + " (each capture needs a name of its own)";
                action.reset();
            }
        }
        if (action) script.lines.push_back({line_number, content, std::move(*action)});
        else result.errors.push_back(where + error);
    }
    if (result.errors.empty()) result.script = std::move(script);
    return result;
}

ScriptParseResult load_script(const fs::path& file) {
    std::string error;
    const auto text = read_input_file(file, kScriptFile, error);
    if (!text) return {std::nullopt, {error}};
    return parse_script(*text, file);
}

}  // namespace shadelab
