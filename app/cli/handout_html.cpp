// Sections: the style sheet; the header; one step (text, check, notes, screenshot); the answer
// key; the page. Everything that is not md4c's output goes through html_escape.
#include "cli/handout_html.h"

#include "cli/html_text.h"
#include "cli/lab_options.h"
#include "ui/imgui_session.h"

#include <algorithm>
#include <cstdio>
#include <variant>

namespace shadelab {

namespace {

// A readable line length; a step is its text beside its screenshot on wide screens, one below the
// other on narrow screens; on paper the picture (kPrintedPictureWidthMm wide) floats at the right
// and the text wraps around it and below it at the page's full width, so that two or three steps
// share a page. On paper no step is split across pages if it fits on one, steps
// follow each other without a forced break, and the answer key starts on a page of its own (to
// hand out later). The page's size and margins follow (print_style).
constexpr const char* kStyle = R"css(
:root { --ink: #1d2430; --quiet: #5b6575; --rule: #d9dee6; --accent: #2b5fb4; --code-bg: #f2f4f7;
        --task: #eaf2ff; --task-edge: #2b5fb4; --question: #fff6e5; --question-edge: #d08a00;
        --notes: #f1f8ee; --notes-edge: #3f8a37; }
* { box-sizing: border-box; }
html { -webkit-text-size-adjust: 100%; }
body { margin: 0; color: var(--ink); background: #fff; font: 16px/1.6 system-ui, -apple-system, "Segoe UI",
       Roboto, "Helvetica Neue", "DejaVu Sans", Arial, sans-serif; }
main { max-width: 76rem; margin: 0 auto; padding: 2.5rem 1.5rem 4rem; }
header { max-width: 44rem; margin-bottom: 2.5rem; }
.kicker { margin: 0; color: var(--quiet); font-size: .85rem; letter-spacing: .08em; text-transform: uppercase; }
h1 { margin: .2rem 0 .6rem; font-size: 2.1rem; line-height: 1.2; }
.summary { margin: 0; font-size: 1.15rem; color: var(--quiet); }
.step { padding: 2rem 0; border-top: 1px solid var(--rule); }
.step > h2 { display: flex; gap: .7rem; align-items: baseline; margin: 0 0 1rem; font-size: 1.4rem; line-height: 1.3; }
.number { flex: none; display: inline-grid; place-items: center; min-width: 1.9rem; height: 1.9rem; padding: 0 .4rem;
          border-radius: 1rem; background: var(--accent); color: #fff; font-size: 1rem; }
.step-body { display: grid; grid-template-columns: minmax(0, 38rem) minmax(0, 1fr); gap: 2rem; align-items: start; }
.step-body > .text { grid-column: 1; grid-row: 1; } .step-body > figure { grid-column: 2; grid-row: 1; }
.text > :first-child { margin-top: 0; }
.text p, .text ul, .text ol, .text blockquote, .text pre { margin: 0 0 .85rem; }
.text ul, .text ol { padding-left: 1.6rem; }
.text li { margin: .2rem 0; }
.text h1, .text h2, .text h3 { margin: 1.2rem 0 .5rem; line-height: 1.3; }
.text h1 { font-size: 1.3rem; } .text h2 { font-size: 1.15rem; } .text h3 { font-size: 1rem; }
.text blockquote { margin-left: 0; padding-left: 1rem; border-left: 4px solid var(--rule); color: var(--quiet); }
.text a { color: var(--accent); }
code, pre { font-family: ui-monospace, "SFMono-Regular", Menlo, Consolas, "DejaVu Sans Mono", monospace; font-size: .9em; }
code { padding: .1em .35em; border-radius: .3em; background: var(--code-bg); }
pre { padding: .8rem 1rem; border-radius: .4rem; background: var(--code-bg); overflow-x: auto; line-height: 1.45; }
pre code { padding: 0; background: none; }
figure { margin: 0; }
figure img { display: block; width: 100%; height: auto; border-radius: .4rem; background: #000; }
figcaption { margin-top: .4rem; color: var(--quiet); font-size: .85rem; }
.check, .teacher-notes { margin: 1.2rem 0 0; padding: .8rem 1rem; border-left: 4px solid; border-radius: 0 .4rem .4rem 0; }
.check p, .teacher-notes p { margin: 0 0 .4rem; } .check > :last-child, .teacher-notes > :last-child { margin-bottom: 0; }
.task { background: var(--task); border-color: var(--task-edge); }
.question { background: var(--question); border-color: var(--question-edge); }
.teacher-notes { background: var(--notes); border-color: var(--notes-edge); }
.label { font-size: .8rem; font-weight: 700; letter-spacing: .06em; text-transform: uppercase; color: var(--quiet); }
.answers { margin: .3rem 0 0; padding-left: 1.8rem; list-style: upper-alpha; }
.answers li { margin: .15rem 0; padding-left: .2rem; }
.hint { color: var(--quiet); }
.answer-key { margin-top: 1rem; padding-top: 2rem; border-top: 3px double var(--rule); max-width: 48rem; }
.answer-key h2 { margin: 0 0 1rem; font-size: 1.5rem; }
.answer-key h3 { margin: 1.4rem 0 .4rem; font-size: 1.05rem; }
.answer-key h3 a { color: inherit; text-decoration: none; }
.answer-key ol { margin: .3rem 0 0; padding-left: 0; list-style: none; }
.answer-key li { margin: .3rem 0; }
.answer-key .correct { font-weight: 600; }
.answer-key .mark { display: inline-block; width: 1.4rem; font-weight: 700; }
.answer-key .correct .mark { color: #2d7a2d; } .answer-key .wrong .mark { color: #a33; }
.explanation { color: var(--quiet); font-weight: 400; }
footer { margin-top: 3rem; color: var(--quiet); font-size: .8rem; }
@media (max-width: 60rem) {
  .step-body { grid-template-columns: minmax(0, 1fr); } .step-body > .text, .step-body > figure { grid-column: 1; grid-row: auto; }
  figure { max-width: 40rem; } }
@media print {
  body { font-size: 9pt; line-height: 1.35; }
  main { max-width: none; padding: 0; }
  header { margin-bottom: 1.2rem; }
  .step { padding: .6rem 0; break-inside: avoid; page-break-inside: avoid; }
  .step > h2 { margin-bottom: .4rem; font-size: 1.15rem; break-after: avoid; page-break-after: avoid; }
  .step-body { display: flow-root; }
  .step-body > figure { float: right; margin: 0 0 2mm 5mm; break-inside: avoid; }
  .text p, .text ul, .text ol, .text blockquote, .text pre { margin-bottom: .6rem; }
  figure img { border: .3mm solid var(--rule); border-radius: 0; background: #fff; }
  .check, .teacher-notes { display: flow-root; margin-top: .6rem; padding: .45rem .8rem; }
  .number { background: none; color: var(--ink); border: 1.5px solid var(--ink); }
  .check, .teacher-notes { break-inside: avoid; -webkit-print-color-adjust: exact; print-color-adjust: exact; }
  .answer-key { break-before: page; page-break-before: always; border-top: none; padding-top: 0; max-width: none; }
  .answer-key section { break-inside: avoid; }
  a { color: inherit; }
}
)css";

// The paper's size and margins, and the pictures' printed width.
std::string print_style(Paper paper) {
    char width[32];
    std::snprintf(width, sizeof width, "%gmm", kPrintedPictureWidthMm);
    return std::string("@page { size: ") + (paper == Paper::Letter ? "letter" : "A4") +
           "; margin: 12mm 14mm; }\n"
           "@media print { .step-body > figure { width: " +
           width + "; } }\n";
}

// The hint of a task is in the answer key, not here: a student tries first.
void append_check(std::string& html, const Check& check) {
    if (const auto* task = std::get_if<Task>(&check)) {
        html += "<div class=\"check task\"><p class=\"label\">Task</p>\n<p>" + html_escape(task->task) + "</p>\n";
        if (!task->hint.empty()) html += "<p class=\"hint\">A hint is in the answer key.</p>\n";
        html += "</div>\n";
        return;
    }
    const Question& question = std::get<Question>(check);
    html += "<div class=\"check question\"><p class=\"label\">Question</p>\n<p>" + html_escape(question.question) +
            "</p>\n<ol class=\"answers\">\n";
    for (const Answer& answer : question.answers) html += "<li>" + html_escape(answer.text) + "</li>\n";
    html += "</ol></div>\n";
}

void append_step(std::string& html, const HandoutContent& content, std::size_t index, std::vector<std::string>& notes) {
    const Step& step = content.lesson.steps[index];
    const std::string number = std::to_string(index + 1);
    html += "<section class=\"step\" id=\"step-" + number + "\">\n<h2><span class=\"number\">" + number +
            "</span><span>" + html_escape(step.title) + "</span></h2>\n<div class=\"step-body\">\n";
    if (index < content.step_pngs.size()) {
        html += "<figure><img src=\"data:image/png;base64," + base64_encode(content.step_pngs[index]) + "\" width=\"" +
                std::to_string(content.image_size.x) + "\" height=\"" + std::to_string(content.image_size.y) +
                "\" alt=\"" + html_escape("The 3D view of step " + number + ": " + step.title) +
                "\">\n<figcaption>Step " + number + " in ShadeLab</figcaption></figure>\n";
    }
    html += "<div class=\"text\">\n";
    std::vector<std::string> taken_out;
    html += filter_urls(markdown_to_html(step.text), content.embed_image, taken_out);
    for (const std::string& note : taken_out) notes.push_back("step " + number + ": " + note);
    if (step.check) append_check(html, *step.check);
    if (content.teacher_notes && !step.teacher_notes.empty())
        html += "<aside class=\"teacher-notes\"><p class=\"label\">Teacher notes</p>\n<p>" +
                html_escape(step.teacher_notes) + "</p></aside>\n";
    html += "</div>\n</div>\n</section>\n";
}

void append_answer_key(std::string& html, const Lesson& lesson) {
    bool any = false;
    for (const Step& step : lesson.steps) any = any || step.check.has_value();
    if (!any) return;
    html += "<section class=\"answer-key\" id=\"answers\">\n<h2>Answer key</h2>\n";
    for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
        const Step& step = lesson.steps[i];
        if (!step.check) continue;
        const std::string number = std::to_string(i + 1);
        html += "<section>\n<h3><a href=\"#step-" + number + "\">Step " + number + ": " + html_escape(step.title) +
                "</a></h3>\n";
        if (const auto* task = std::get_if<Task>(&*step.check)) {
            if (!task->hint.empty())
                html += "<p class=\"hint\"><strong>Hint:</strong> " + html_escape(task->hint) + "</p>\n";
            html += "<p>" +
                    html_escape(task->success.empty() ? "The task is done when every condition holds."
                                                      : task->success) +
                    "</p>\n";
        } else {
            const Question& question = std::get<Question>(*step.check);
            html += "<ol>\n";
            for (std::size_t a = 0; a < question.answers.size(); ++a) {
                const Answer& answer = question.answers[a];
                html += std::string("<li class=\"") + (answer.correct ? "correct" : "wrong") +
                        "\"><span class=\"mark\">" + (answer.correct ? "✓" : "✗") + "</span>" + answer_letter(a) +
                        ". " + html_escape(answer.text) +
                        (answer.correct ? " <span class=\"explanation\">(correct)</span>" : "");
                if (!answer.explanation.empty())
                    html += "<br><span class=\"mark\"></span><span class=\"explanation\">" +
                            html_escape(answer.explanation) + "</span>";
                html += "</li>\n";
            }
            html += "</ol>\n";
        }
        html += "</section>\n";
    }
    html += "</section>\n";
}

}  // namespace

std::optional<Paper> parse_paper(const std::string& word) {
    if (word == "a4") return Paper::A4;
    if (word == "letter") return Paper::Letter;
    return std::nullopt;
}

float printed_ui_scale(int image_width) {
    constexpr double kMmPerPoint = 25.4 / 72.0;
    const double mm_per_pixel = kPrintedPictureWidthMm / double(image_width);
    const double scale = kSmallestPrintedTextPt * kMmPerPoint / (kDesignMonoFontSize * mm_per_pixel);
    return std::clamp(float(scale), kMinUiScale, kMaxUiScale);
}

std::string answer_letter(std::size_t index) {
    std::string letters;
    for (std::size_t n = index + 1; n > 0; n = (n - 1) / 26) letters.insert(letters.begin(), char('A' + (n - 1) % 26));
    return letters;
}

std::string handout_html(const HandoutContent& content, std::vector<std::string>& notes) {
    const Lesson& lesson = content.lesson;
    std::string html;
    html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            // A handout is a document: no script runs and nothing is fetched, whatever a lesson says.
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
            "style-src 'unsafe-inline'\">\n"
            "<title>" +
            html_escape(lesson.title) + " — ShadeLab handout</title>\n<style>" + kStyle + print_style(content.paper) +
            "</style>\n"
            "</head>\n<body>\n<main>\n<header>\n<p class=\"kicker\">ShadeLab lesson</p>\n<h1>" +
            html_escape(lesson.title) + "</h1>\n";
    if (!lesson.summary.empty()) html += "<p class=\"summary\">" + html_escape(lesson.summary) + "</p>\n";
    html += "</header>\n";
    for (std::size_t i = 0; i < lesson.steps.size(); ++i) append_step(html, content, i, notes);
    append_answer_key(html, lesson);
    html += "<footer>Made with <code>shadelab handout</code>";
    if (content.teacher_notes) html += " (with teacher notes)";
    html += ".</footer>\n</main>\n</body>\n</html>\n";
    return html;
}

}  // namespace shadelab
