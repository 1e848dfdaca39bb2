// Every decimal number and every angle that a shipped lesson's step states (in its text, its
// question, its answers and their explanations) is backed by a claim of that step, which
// `shadelab check-lesson` judges against the lab (tests/cli/test_check_lesson.cpp), or is a target
// the step's task requires (the text says what the task asks; its script proves the task). Exempt
// are the numbers of a wrong answer (false on purpose; its explanation is checked) and the few pure
// maths fragments of kPureMaths, each with its reason.
#include "lessons/lesson_parser.h"

#include "core/params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

struct Exemption {
    std::string fragment;  // as written in a lesson; the numbers inside it need no claim
    std::string reason;
};

// Statements about numbers, not about what the lab shows.
const std::vector<Exemption> kPureMaths{
    {"cos 45° ≈ 0.707", "cos 45° = √2/2 = 0.7071"},
    {"11.9° for α = 32 and 6.0° for α = 128", "θ½ = arccos(2^(−1/α)): 11.88° and 5.96°"},
    {"from 11.9° to 8.4°", "arccos(2^(−1/32)) = 11.88°, arccos(2^(−1/64)) = 8.41°"},
    {"about 0.71 times", "1/√2 = 0.7071"},
    {"only about 3° from (0, 0, 1)", "arccos of the v_z = 0.999 the step claims: 2.6°"},
    {"1/12 ≈ 5°", "1/12 rad = 4.8°"},
    {"= 30°. What is ∠(n, h)?", "a point the question supposes, not one the lab shows"},
    {"Half of it: 15°", "half of the question's supposed 30°"},
    {"cos 40.2°", "half the ∠(l, v) = 80.4° the step claims"},
    {"cos²(78.2°) ≈ 0.04", "half the ∠(l, v) = 156.4° the step claims: cos² 78.2° = 0.042"},
    {"S⁻¹ = diag(0.625, 2, 1)", "the inverse of the scale (1.6, 0.5, 1) the lesson claims: 1/1.6 = 0.625"},
    {"S = diag(2, 0.5, 1). What is", "a scale the question supposes, not the step's"},
    {"S⁻¹ n = (0.5, 2, 0)/√2", "S⁻¹ = diag(0.5, 2, 1) of the question's supposed scale"},
    {"√2 ≈ 1.41", "√2 = 1.4142"},
    {"cot 6° ≈ 9.5 at 12°", "cot(12°/2) = 1/tan 6° = 9.514"},
    {"cot 22.5° ≈ 2.41", "cot 22.5° = 1 + √2 = 2.414"},
    {"cot 45° = 1", "tan 45° = 1"},
    {"0°, yellow 90°", "the heatmap's colour scale (ui/heatmap_legend.cpp: violet at 0°, yellow from 90°)"},
    {"n = (0, 1, 0) and l = (0.6, 0.8, 0)", "a point the question supposes, worked by hand"},
    {"(−0.6, 0.8, 0)", "r = 2(n·l)n − l for the question's supposed n and l"},
    {"n·l = 0.8, so r = 1.6·(0, 1, 0) − (0.6, 0.8, 0)", "the same, worked out: n·l = 0.8, 2(n·l) = 1.6"},
    {"If l and v are 90° apart", "an angle the question supposes"},
    {"so for 90° it is", "the question's supposed angle"},
    {"0.707^128", "(√2/2)^128 = 2^−64"},
};

struct Number {
    float value = 0.0f;
    int decimals = 0;
    std::size_t begin = 0, end = 0;  // bytes of the text
    std::string text;
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The decimal numbers ("0.30", "−0.500") and angles ("73°", "21.5°") of a text. A minus sign counts
// when it touches the digits ("−0.5", not "0.552 − 0.132").
std::vector<Number> numbers_in(const std::string& text) {
    const std::string minus = "−", degree = "°";
    std::vector<Number> found;
    for (std::size_t i = 0; i < text.size();) {
        if (!is_digit(text[i]) || (i > 0 && (is_digit(text[i - 1]) || text[i - 1] == '.'))) {
            ++i;
            continue;
        }
        std::size_t begin = i, end = i;
        while (end < text.size() && is_digit(text[end])) ++end;
        int decimals = 0;
        if (end + 1 < text.size() && text[end] == '.' && is_digit(text[end + 1])) {
            ++end;
            while (end < text.size() && is_digit(text[end])) ++end, ++decimals;
        }
        const bool angle = text.compare(end, degree.size(), degree) == 0;
        bool negative = false;
        if (begin >= minus.size() && text.compare(begin - minus.size(), minus.size(), minus) == 0) {
            negative = true;
            begin -= minus.size();
        } else if (begin >= 1 && text[begin - 1] == '-') {
            negative = true;
            begin -= 1;
        }
        if (decimals > 0 || angle) {
            const std::string digits = text.substr(i, end - i);
            const float magnitude = std::stof(digits);
            found.push_back({negative ? -magnitude : magnitude, decimals, begin, end + (angle ? degree.size() : 0),
                             text.substr(begin, end + (angle ? degree.size() : 0) - begin)});
        }
        i = end;
    }
    return found;
}

// The numbers of an equals value: "1.6,0.5,1" holds 1.6, 0.5 and 1; "64" holds 64.
std::vector<float> numbers_of(const std::string& equals) {
    std::vector<float> values;
    std::size_t start = 0;
    while (start <= equals.size()) {
        const std::size_t comma = std::min(equals.find(',', start), equals.size());
        if (const auto value = parse_float(equals.substr(start, comma - start))) values.push_back(*value);
        start = comma + 1;
    }
    return values;
}

// A claim backs a number written with d decimals when it says that number to that precision: a
// range at most four units of the last digit wide that meets [x − ½ unit, x + ½ unit], a single
// bound within half a unit of x, or an equals value holding x.
bool backs(const Requirement& claim, const Number& n) {
    const float unit = std::pow(10.0f, float(-n.decimals));
    const float half = 0.5f * unit + 1e-5f * std::max(1.0f, std::abs(n.value));
    if (claim.equals) {
        const auto values = numbers_of(*claim.equals);
        return std::any_of(values.begin(), values.end(), [&](float v) { return std::abs(v - n.value) <= half; });
    }
    if (claim.min && claim.max)
        return *claim.max - *claim.min <= 4.0f * unit + 1e-5f && *claim.min <= n.value + half &&
               *claim.max >= n.value - half;
    const float bound = claim.min ? *claim.min : claim.max.value_or(0.0f);
    return std::abs(bound - n.value) <= half;
}

struct Text {
    std::string where;  // "the text", "answer 2", ...
    const std::string* text;
};

std::vector<Text> statements_of(const Step& step) {
    std::vector<Text> texts{{"the text", &step.text}};
    if (step.check)
        if (const auto* question = std::get_if<Question>(&*step.check)) {
            texts.push_back({"the question", &question->question});
            for (std::size_t i = 0; i < question->answers.size(); ++i) {
                const Answer& a = question->answers[i];
                if (a.correct) texts.push_back({"answer " + std::to_string(i + 1), &a.text});
                texts.push_back({"the explanation of answer " + std::to_string(i + 1), &a.explanation});
            }
        }
    return texts;
}

// The requirements that back a step's numbers: its claims, and its task's targets.
std::vector<Requirement> backers_of(const Step& step) {
    std::vector<Requirement> backers;
    for (const Claim& c : step.claims) backers.push_back(c.requirement);
    if (step.check)
        if (const auto* task = std::get_if<Task>(&*step.check))
            backers.insert(backers.end(), task->requirements.begin(), task->requirements.end());
    return backers;
}

std::vector<fs::path> shipped_lessons() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(SHADELAB_SOURCE_DIR) / "lessons"))
        if (entry.path().extension() == ".toml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

TEST(LessonNumbers, TheTokensAreTheDecimalsAndTheAngles) {
    const auto found = numbers_in("n·l ≈ 0.30, ∠(n, l) ≈ 73°, r = (−0.925, 1.5), 0.552 − 0.132, α = 32, 3×3");
    std::vector<std::string> texts;
    for (const Number& n : found) texts.push_back(n.text);
    EXPECT_EQ(texts, (std::vector<std::string>{"0.30", "73°", "−0.925", "1.5", "0.552", "0.132"}));
    EXPECT_FLOAT_EQ(found[2].value, -0.925f);
    EXPECT_EQ(found[0].decimals, 2);
}

TEST(LessonNumbers, AClaimBacksANumberOnlyToItsPrecision) {
    const Number n = numbers_in("n·l ≈ 0.30").front();
    EXPECT_TRUE(backs({"readout.n_dot_l", 0.29f, 0.31f, std::nullopt}, n));
    EXPECT_TRUE(backs({"readout.n_dot_l", 0.302f, 0.306f, std::nullopt}, n));
    EXPECT_FALSE(backs({"readout.n_dot_l", 0.2f, 0.4f, std::nullopt}, n)) << "too wide to say 0.30";
    EXPECT_FALSE(backs({"readout.n_dot_l", 0.31f, 0.33f, std::nullopt}, n)) << "says 0.32, not 0.30";
    EXPECT_TRUE(backs({"scale", std::nullopt, std::nullopt, "1.6,0.3,1"}, numbers_in("scale 0.30").front()));
    EXPECT_TRUE(backs({"readout.r_dot_v", 0.97f, std::nullopt, std::nullopt}, numbers_in("at least 0.97").front()));
    EXPECT_FALSE(backs({"readout.r_dot_v", 0.9f, std::nullopt, std::nullopt}, numbers_in("about 0.97").front()));
}

TEST(LessonNumbers, EveryNumberAShippedStepStatesIsClaimed) {
    std::set<std::string> used_exemptions;
    std::size_t numbers = 0;
    for (const fs::path& file : shipped_lessons()) {
        const LessonLoadResult loaded = load_lesson(file);
        ASSERT_TRUE(loaded.lesson) << loaded.errors.front();
        for (std::size_t s = 0; s < loaded.lesson->steps.size(); ++s) {
            const Step& step = loaded.lesson->steps[s];
            const std::vector<Requirement> backers = backers_of(step);
            for (const Text& t : statements_of(step)) {
                std::vector<std::pair<std::size_t, std::size_t>> exempt;  // byte ranges of pure maths
                for (const Exemption& e : kPureMaths)
                    for (std::size_t at = t.text->find(e.fragment); at != std::string::npos;
                         at = t.text->find(e.fragment, at + 1)) {
                        exempt.emplace_back(at, at + e.fragment.size());
                        used_exemptions.insert(e.fragment);
                    }
                for (const Number& n : numbers_in(*t.text)) {
                    ++numbers;
                    const bool pure = std::any_of(exempt.begin(), exempt.end(), [&](const auto& range) {
                        return n.begin >= range.first && n.end <= range.second;
                    });
                    const bool claimed = std::any_of(backers.begin(), backers.end(),
                                                     [&](const Requirement& r) { return backs(r, n); });
                    if (!pure && !claimed)
                        ADD_FAILURE() << file.filename().string() << " step " << s + 1 << " (" << step.title
                                      << "): " << n.text << " in " << t.where
                                      << " is backed by no claim or task target of the step";
                }
            }
        }
    }
    EXPECT_GT(numbers, 100u) << "the lessons state numbers; the scan found too few";
    for (const Exemption& e : kPureMaths)
        EXPECT_TRUE(used_exemptions.count(e.fragment))
            << "exemption '" << e.fragment << "' (" << e.reason << ") matches no lesson: remove it";
}
