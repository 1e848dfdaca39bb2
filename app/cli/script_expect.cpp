#include "cli/script_expect.h"

#include "core/message_text.h"
#include "core/params.h"
#include "lessons/check.h"
#include "lessons/check_keys.h"

namespace shadelab {

namespace {

constexpr const char* kExpectations =
    "KEY=VALUE, KEY != VALUE, KEY MIN..MAX, KEY >= X, KEY <= X, picked, nothing-picked, step N, "
    "check passed|failing, answer right|wrong";

std::string join(const std::vector<std::string>& words) {
    std::string text;
    for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
    return text;
}

// "KEY=VALUE", "KEY != VALUE", "KEY MIN..MAX", "KEY >= X", "KEY <= X".
std::optional<ScriptAction> parse_value(const std::string& text, std::string& error) {
    ExpectValue expect;
    Requirement& r = expect.requirement;
    std::string op;
    std::size_t at = std::string::npos;
    for (const char* candidate : {"!=", ">=", "<=", "="})
        if ((at = text.find(candidate)) != std::string::npos) {
            op = candidate;
            break;
        }
    std::string value;
    if (op.empty()) {  // KEY MIN..MAX
        at = text.find(' ');
        value = at == std::string::npos ? "" : std::string(trim(text.substr(at)));
        if (value.find("..") == std::string::npos) {
            error = "expect " + in_quotes(text) + " is not accepted (accepted: " + kExpectations + ")";
            return std::nullopt;
        }
        op = "..";
    } else {
        value = std::string(trim(text.substr(at + op.size())));
    }
    r.key = std::string(trim(text.substr(0, at)));
    const auto key = CheckKey::find(r.key);
    if (!key) {
        error = "expect: unknown key " + in_quotes(r.key) + " (" + check_key_suggestion(r.key) +
                "accepted: " + check_keys_accepted() + ")";
        return std::nullopt;
    }
    if (op == "=" || op == "!=") {
        if (!key->allows_equals()) {
            error = "expect: " + r.key + " is compared with ranges only (accepted: " + r.key + " MIN..MAX, " + r.key +
                    " >= X, " + r.key + " <= X)";
            return std::nullopt;
        }
        r.equals = key->text_form(value);
        if (!r.equals)
            error = "expect: " + r.key + " " + in_quotes(value) + " is not accepted (" + key->accepted() + ")";
        expect.differs = op == "!=";
        return r.equals ? std::optional<ScriptAction>(expect) : std::nullopt;
    }
    if (!key->is_number()) {
        error = "expect: " + r.key + " is not a number (accepted: " + r.key + "=VALUE or " + r.key + " != VALUE)";
        return std::nullopt;
    }
    const auto dots = value.find("..");
    const auto low = op == ".." ? parse_float(value.substr(0, dots)) : std::nullopt;
    const auto high = op == ".." ? parse_float(value.substr(dots + 2)) : std::nullopt;
    if (op == ">=") r.min = parse_float(value);
    if (op == "<=") r.max = parse_float(value);
    if (op == "..") r.min = low, r.max = high;
    const bool valid = op == ">=" ? r.min.has_value() : op == "<=" ? r.max.has_value() : low && high && *low <= *high;
    if (!valid) {
        const std::string written = op == ".." ? r.key + " " + value : r.key + " " + op + " " + value;
        error = "expect: " + in_quotes(written) + " is not accepted (expected " +
                (op == ".." ? "MIN..MAX, two numbers with MIN <= MAX" : "a number") + ")";
        return std::nullopt;
    }
    return expect;
}

const LessonPlayer& require_open_lesson(const ExpectContext& c, const char* what) {
    if (!c.lesson) throw ScriptError(std::string(what) + " needs a lesson open (lesson FILE)");
    return *c.lesson;
}

std::string step_name(const LessonPlayer& lesson) { return "step " + std::to_string(lesson.step() + 1); }

std::optional<std::string> check_value(const ExpectValue& e, const ExpectContext& c) {
    const RequirementResult r =
        evaluate_task(Task{"", "", "", {e.requirement}}, c.state, c.readouts).requirements.front();
    if (!e.differs) return r.holds ? std::nullopt : std::optional(r.message());
    const auto key = CheckKey::find(r.key);
    const bool defined = key && key->current_text(c.state, c.readouts);
    if (defined && !r.holds) return std::nullopt;
    return r.key + " is " + r.value + ", needs anything but " + r.needs;
}

std::optional<std::string> check_task(const ExpectCheck& e, const ExpectContext& c) {
    const LessonPlayer& lesson = require_open_lesson(c, "expect check");
    if (!lesson.current().check || !std::holds_alternative<Task>(*lesson.current().check))
        throw ScriptError("expect check: " + step_name(lesson) + " has no task");
    const CheckResult* result = lesson.task_result();
    if (!result) return "the task was not evaluated (the lesson pane is drawn only while the panels are on)";
    if (result->passed == e.passed) return std::nullopt;
    std::string why;
    for (const RequirementResult& r : result->requirements)
        if (!e.passed || !r.holds) why += (why.empty() ? "" : "; ") + r.message();
    return std::string(result->passed ? "the task passed: " : "the task is failing: ") + why;
}

std::optional<std::string> check_answer(const ExpectAnswer& e, const ExpectContext& c) {
    const LessonPlayer& lesson = require_open_lesson(c, "expect answer");
    const Question* question = lesson.current().check ? std::get_if<Question>(&*lesson.current().check) : nullptr;
    if (!question) throw ScriptError("expect answer: " + step_name(lesson) + " has no question");
    const auto chosen = lesson.chosen_answer();
    if (!chosen) return "no answer is chosen on " + step_name(lesson);
    const bool right = question->answers[*chosen].correct;
    if (right == e.right) return std::nullopt;
    return "answer " + std::to_string(*chosen + 1) + " is " + (right ? "right" : "wrong");
}

}  // namespace

std::optional<ScriptAction> parse_expectation(const std::vector<std::string>& words, std::string& error) {
    const std::size_t n = words.size();
    const std::string first = n > 0 ? words[0] : "";
    const std::string second = n > 1 ? words[1] : "";
    if (n == 1 && first == "picked") return ExpectPicked{true};
    if (n == 1 && first == "nothing-picked") return ExpectPicked{false};
    if (first == "step") {
        const auto step = n == 2 ? parse_int(second) : std::nullopt;
        if (step && *step >= 1) return ExpectStep{std::size_t(*step - 1)};
        error = "expect step needs a step number from 1 (expect step N)";
        return std::nullopt;
    }
    if (first == "check") {
        if (n == 2 && (second == "passed" || second == "failing")) return ExpectCheck{second == "passed"};
        error = "expect check needs passed or failing";
        return std::nullopt;
    }
    if (first == "answer") {
        if (n == 2 && (second == "right" || second == "wrong")) return ExpectAnswer{second == "right"};
        error = "expect answer needs right or wrong";
        return std::nullopt;
    }
    if (n == 0) {
        error = std::string("expect needs something to expect (accepted: ") + kExpectations + ")";
        return std::nullopt;
    }
    return parse_value(join(words), error);
}

bool is_expectation(const ScriptAction& a) {
    return std::holds_alternative<ExpectValue>(a) || std::holds_alternative<ExpectPicked>(a) ||
           std::holds_alternative<ExpectStep>(a) || std::holds_alternative<ExpectCheck>(a) ||
           std::holds_alternative<ExpectAnswer>(a);
}

std::optional<std::string> check_expectation(const ScriptAction& action, const ExpectContext& c) {
    if (const auto* e = std::get_if<ExpectValue>(&action)) return check_value(*e, c);
    if (const auto* e = std::get_if<ExpectCheck>(&action)) return check_task(*e, c);
    if (const auto* e = std::get_if<ExpectAnswer>(&action)) return check_answer(*e, c);
    if (const auto* e = std::get_if<ExpectStep>(&action)) {
        const LessonPlayer& lesson = require_open_lesson(c, "expect step");
        if (lesson.step() == e->step) return std::nullopt;
        return "the lesson shows " + step_name(lesson) + ", not step " + std::to_string(e->step + 1);
    }
    const bool picked = std::get<ExpectPicked>(action).picked;
    if (c.state.pick.active == picked) return std::nullopt;
    return picked ? std::string("nothing is picked")
                  : "a point is picked at " + format_float(c.state.pick.position.x) + "," +
                        format_float(c.state.pick.position.y) + "," + format_float(c.state.pick.position.z);
}

}  // namespace shadelab
