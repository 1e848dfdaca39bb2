// A step never tells the student (or the teacher) to open a group of the panel that is already
// open at that step: one open from the start, or one the step opens because it highlights one of
// its controls or its task checks one of its values (ui/panel.h). The rule, per sentence: a
// sentence of the step's texts that names such a group must not say "open".
#include "lessons/lesson_parser.h"
#include "ui/panel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

// Lower case, Markdown emphasis and line breaks gone: "**Light and\nmaterial**" is "light and material".
std::string plain(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '*' || c == '_') continue;
        out += c == '\n' ? ' ' : char(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

std::vector<std::string> sentences(const std::string& text) {
    std::vector<std::string> list(1);
    for (const char c : plain(text)) {
        list.back() += c;
        if (c == '.' || c == '!' || c == '?' || c == ':' || c == ';') list.emplace_back();
    }
    return list;
}

bool says_open(const std::string& sentence) {
    for (std::size_t at = sentence.find("open"); at != std::string::npos; at = sentence.find("open", at + 1)) {
        const bool starts = at == 0 || !std::isalpha(static_cast<unsigned char>(sentence[at - 1]));
        const std::size_t end = at + 4;
        const bool ends = end == sentence.size() || !std::isalpha(static_cast<unsigned char>(sentence[end]));
        if (starts && ends) return true;
    }
    return false;
}

// The sentences of texts that tell the reader to open one of groups: "group: sentence".
std::vector<std::string> open_what_is_open(const std::vector<std::string>& texts,
                                           const std::vector<const PanelGroup*>& groups) {
    std::vector<std::string> problems;
    for (const std::string& text : texts)
        for (const std::string& sentence : sentences(text))
            for (const PanelGroup* group : groups)
                if (says_open(sentence) && sentence.find(plain(group->title)) != std::string::npos)
                    problems.push_back(std::string(group->title) + ": \"" + sentence + "\"");
    return problems;
}

// What a step shows the reader, and what it points the panel at.
std::vector<std::string> step_texts(const Step& step) {
    std::vector<std::string> texts{step.title, step.text, step.teacher_notes};
    if (!step.check) return texts;
    if (const Task* task = std::get_if<Task>(&*step.check)) {
        texts.insert(texts.end(), {task->task, task->success, task->hint});
    } else {
        const Question& question = std::get<Question>(*step.check);
        texts.push_back(question.question);
        for (const Answer& answer : question.answers) texts.insert(texts.end(), {answer.text, answer.explanation});
    }
    return texts;
}

std::vector<std::string> pointed_at(const Step& step) {
    std::vector<std::string> keys = step.highlight;
    if (step.check)
        if (const Task* task = std::get_if<Task>(&*step.check))
            for (const Requirement& r : task->requirements) keys.push_back(r.key);
    return keys;
}

}  // namespace

TEST(StepTexts, NeverSayToOpenAGroupThatIsOpen) {
    int steps = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(SHADELAB_SOURCE_DIR) / "lessons")) {
        if (entry.path().extension() != ".toml") continue;
        const LessonLoadResult loaded = load_lesson(entry.path());
        ASSERT_TRUE(loaded.lesson) << loaded.errors.front();
        for (std::size_t i = 0; i < loaded.lesson->steps.size(); ++i, ++steps) {
            const Step& step = loaded.lesson->steps[i];
            std::vector<const PanelGroup*> open;
            for (const PanelGroup& group : panel_groups())
                if (group.open_at_first || points_at(group, pointed_at(step))) open.push_back(&group);
            for (const std::string& problem : open_what_is_open(step_texts(step), open))
                ADD_FAILURE() << entry.path().filename().string() << " step " << i + 1
                              << " says to open a group that is open, " << problem;
        }
    }
    EXPECT_GT(steps, 0) << "no lesson steps found";
}

// The check must be able to fail, and must not fail on other uses of the word.
TEST(StepTexts, TheCheckFindsOpenNextToAGroupsName) {
    const PanelGroup mesh{"Mesh", {"mesh"}, false};
    EXPECT_EQ(open_what_is_open({"Open the **Mesh** group and drag it."}, {&mesh}).size(), 1u);
    EXPECT_EQ(open_what_is_open({"The Mesh group (click its header\nto open it): it holds"}, {&mesh}).size(), 1u);
    EXPECT_TRUE(open_what_is_open({"In the Mesh group, drag it. Then open your eyes."}, {&mesh}).empty());
    EXPECT_TRUE(open_what_is_open({"The Mesh group reopens."}, {&mesh}).empty());
}
