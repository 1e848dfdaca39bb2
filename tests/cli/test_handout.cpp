// `shadelab handout`: one self-contained HTML page per lesson, with every step's title, text (as
// HTML), check and screenshot, the answer key (with the hints) at the end, teacher notes only on
// request, laid out for A4 or Letter, its pictures light and labelled for paper unless told
// otherwise; bad input exits 2 with one line per problem and writes nothing. How it prints in a
// real browser is tests/print/handout_print_test.sh.
#include "cli/cli_fixture.h"
#include "cli/handout_html.h"
#include "core/png_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>

namespace shadelab::test {

namespace {

constexpr const char* kLesson = R"toml(
title = "Tags <b> & \"quotes\""
summary = "A summary with <script>alert(1)</script>"

[[step]]
title = "First <step>"
text = """
Some *emphasis*, `n·h` code and a list:

- one
- two
"""
teacher_notes = "Secret note for <teachers>"
[step.state]
lighting = "blinn-phong"
[step.check]
type = "choice"
question = "Which is right?"
[[step.check.answer]]
text = "Wrong one"
explanation = "Not this."
[[step.check.answer]]
text = "Right one"
correct = true
explanation = "Because it is right."

[[step]]
title = "Second step"
text = "Drag α′."
[step.check]
type = "task"
task = "Make alpha' big."
success = "Well done: big."
hint = "Drag it to the right."
[[step.check.require]]
key = "blinn_exponent"
min = 100
)toml";

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

std::string base64_decode(const std::string& text) {
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string bytes;
    unsigned bits = 0;
    int count_bits = 0;
    for (char c : text) {
        const std::size_t value = alphabet.find(c);
        if (value == std::string::npos) break;  // '=' padding or the end
        bits = (bits << 6) | unsigned(value);
        count_bits += 6;
        if (count_bits >= 8) {
            count_bits -= 8;
            bytes += char((bits >> count_bits) & 0xFF);
        }
    }
    return bytes;
}

// The picture of the first step in a handout.
std::optional<Image> first_picture(const std::string& html, const std::filesystem::path& scratch) {
    const std::string marker = "data:image/png;base64,";
    const std::size_t data = html.find(marker) + marker.size();
    { std::ofstream(scratch, std::ios::binary) << base64_decode(html.substr(data, html.find('"', data) - data)); }
    return read_png(scratch);
}

}  // namespace

class HandoutTest : public CliTest {
protected:
    std::string lesson_;
    void SetUp() override {
        CliTest::SetUp();
        lesson_ = write_input("lesson.toml", kLesson).string();
    }
};

TEST_F(HandoutTest, WritesOneHtmlFileWithEveryStepAndItsScreenshot) {
    const auto r = shadelab({"handout", lesson_, "--out", "out", "--size", "96x64"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(outputs(), (std::set<std::string>{"out", "out/lesson.html"}));
    const std::string html = read_file(path("out/lesson.html"));
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("First &lt;step&gt;"), std::string::npos);
    EXPECT_NE(html.find("Second step"), std::string::npos);
    EXPECT_EQ(count(html, "data:image/png;base64,"), 2u);
    EXPECT_EQ(count(html, "<script"), 0u) << "no script, not even one a lesson writes";
    EXPECT_EQ(count(html, " src=\"http"), 0u) << "nothing outside the file";

    const std::size_t data = html.find("data:image/png;base64,") + std::string("data:image/png;base64,").size();
    const std::string png = base64_decode(html.substr(data, html.find('"', data) - data));
    ASSERT_EQ(png.substr(1, 3), "PNG");
    const auto decoded_path = dir() / "decoded.png";
    { std::ofstream(decoded_path, std::ios::binary) << png; }
    const auto image = read_png(decoded_path);
    ASSERT_TRUE(image);
    EXPECT_EQ(image->width, 96);
    EXPECT_EQ(image->height, 64);
}

TEST_F(HandoutTest, MarkdownBecomesHtmlAndOtherTextIsEscaped) {
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "out", "--size", "32x24"}).exit_code, 0);
    const std::string html = read_file(path("out/lesson.html"));
    EXPECT_NE(html.find("<em>emphasis</em>"), std::string::npos);
    EXPECT_NE(html.find("<code>n·h</code>"), std::string::npos);
    EXPECT_NE(html.find("<li>one</li>"), std::string::npos);
    EXPECT_NE(html.find("Tags &lt;b&gt; &amp; &quot;quotes&quot;"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
    EXPECT_EQ(html.find("<b>"), std::string::npos);
    EXPECT_NE(html.find("Make alpha&#39; big."), std::string::npos);
}

TEST_F(HandoutTest, TheAnswerKeyComesAfterTheStepsWithTheCorrectAnswers) {
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "out", "--size", "32x24"}).exit_code, 0);
    const std::string html = read_file(path("out/lesson.html"));
    const std::size_t key = html.find("Answer key");
    ASSERT_NE(key, std::string::npos);
    EXPECT_LT(html.find("Which is right?"), key);
    EXPECT_LT(html.find("<li>Right one</li>"), key) << "the answers are listed with the question";
    const std::string answers = html.substr(key);
    EXPECT_NE(answers.find("class=\"correct\"><span class=\"mark\">✓</span>B. Right one"), std::string::npos)
        << answers;
    EXPECT_NE(answers.find("Because it is right."), std::string::npos);
    EXPECT_EQ(html.find("Because it is right."), key + answers.find("Because it is right.")) << "only in the key";
    EXPECT_NE(answers.find("Well done: big."), std::string::npos);
    EXPECT_EQ(html.find("Well done: big."), key + answers.find("Well done: big."));
    EXPECT_NE(answers.find("<strong>Hint:</strong> Drag it to the right."), std::string::npos) << answers;
    EXPECT_EQ(html.find("Drag it to the right."), key + answers.find("Drag it to the right.")) << "only in the key";
    EXPECT_LT(html.find("A hint is in the answer key."), key) << "the task says where its hint is";
}

TEST_F(HandoutTest, LaidOutForA4OrLetter) {
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "a4", "--size", "32x24"}).exit_code, 0);
    const std::string a4 = read_file(path("a4/lesson.html"));
    EXPECT_NE(a4.find("@page { size: A4;"), std::string::npos);
    EXPECT_NE(a4.find(".step-body > figure { width: 64mm; }"), std::string::npos);
    EXPECT_NE(a4.find("break-inside: avoid"), std::string::npos) << "a step stays on one page";
    EXPECT_EQ(count(a4, "break-before: page"), 1u) << "only the answer key starts a page";
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "letter", "--size", "32x24", "--paper=letter"}).exit_code, 0);
    EXPECT_NE(read_file(path("letter/lesson.html")).find("@page { size: letter;"), std::string::npos);
}

TEST_F(HandoutTest, PicturesAreLightAndTheirTextPrintsLegibly) {
    // 6.5 pt = 2.293 mm for the 14-pixel numbers; a picture 800 pixels wide printed 64 mm wide has
    // 0.08 mm pixels, so they need 2.293 / (14 * 0.08) = 2.047 times their size.
    EXPECT_NEAR(printed_ui_scale(800), 2.047f, 0.001f);
    EXPECT_NEAR(printed_ui_scale(1600), 4.0f, 1e-6f) << "at most the largest UI scale";
    EXPECT_NEAR(printed_ui_scale(32), 0.5f, 1e-6f) << "at least the smallest";

    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "light", "--size", "64x48"}).exit_code, 0);
    const auto light = first_picture(read_file(path("light/lesson.html")), dir() / "light.png");
    ASSERT_TRUE(light);
    EXPECT_GT(light->color(1, 1).x, 0.95f) << "white behind the surface: the light theme";
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "dark", "--size", "64x48", "--theme", "dark"}).exit_code, 0);
    const auto dark = first_picture(read_file(path("dark/lesson.html")), dir() / "dark.png");
    ASSERT_TRUE(dark);
    EXPECT_LT(dark->color(1, 1).x, 0.3f) << "--theme chooses another";
}

TEST_F(HandoutTest, SetAppliesOverEveryStep) {
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "out", "--size", "64x48", "--set", "background=1,0,1"}).exit_code,
              0);
    const auto picture = first_picture(read_file(path("out/lesson.html")), dir() / "set.png");
    ASSERT_TRUE(picture);
    EXPECT_EQ(picture->color(1, 1), glm::vec3(1.0f, 0.0f, 1.0f));
}

TEST_F(HandoutTest, TeacherNotesOnlyWithTheFlag) {
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "plain", "--size", "32x24"}).exit_code, 0);
    EXPECT_EQ(read_file(path("plain/lesson.html")).find("Secret note"), std::string::npos);
    ASSERT_EQ(shadelab({"handout", lesson_, "--out", "notes", "--size", "32x24", "--teacher-notes"}).exit_code, 0);
    EXPECT_NE(read_file(path("notes/lesson.html")).find("Secret note for &lt;teachers&gt;"), std::string::npos);
}

TEST_F(HandoutTest, AShippedLessonMakesAHandout) {
    const std::string lesson = std::string(SHADELAB_SOURCE_DIR) + "/lessons/03-blinn-phong-halfway.toml";
    const auto r = shadelab({"handout", lesson, "--out", ".", "--size", "64x48"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string html = read_file(path("03-blinn-phong-halfway.html"));
    EXPECT_EQ(count(html, "<section class=\"step\""), 10u);
    EXPECT_EQ(count(html, "data:image/png;base64,"), 10u);
    EXPECT_NE(html.find("The classic mistake: h = ½(l + v)"), std::string::npos);
    EXPECT_NE(r.out.find("03-blinn-phong-halfway.html"), std::string::npos) << r.out;
}

TEST_F(HandoutTest, BadInputExitsTwoAndWritesNothing) {
    EXPECT_BAD_INPUT(shadelab({"handout"}), "handout needs a lesson file", "handout needs --out DIR");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_}), "handout needs --out DIR");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out"}), "--out needs a value: a folder for the handout (DIR)");
    EXPECT_BAD_INPUT(shadelab({"handout", "missing.toml", "--out", "out"}), "missing.toml: cannot open");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out", "out", "--frobnicate"}),
                     "unknown option '--frobnicate' for handout (accepted: --out DIR, --size WxH, --paper a4|letter, "
                     "--set KEY=VALUE, --teacher-notes, --theme NAME, --ui-scale F, --high-contrast, "
                     "--no-antialiasing)");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out", "out", "--paper", "a5"}),
                     "--paper 'a5' is not accepted: expected a4 or letter");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out", "out", "--set", "shininess=3"}),
                     "--set unknown key 'shininess'");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out", "out", "--set", "blinn_exponent=-1"}),
                     "--set blinn_exponent: '-1' is not accepted");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out", "out", "--theme", "sepia"}), "--theme 'sepia'");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out", "out", "--size", "0x5"}),
                     "--size '0x5' is not accepted: expected WxH, each side from 1 to 8192");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, "--out", "out", "--size"}), "--size needs a value");
    EXPECT_BAD_INPUT(shadelab({"handout", lesson_, lesson_, "--out", "out"}), "handout takes one lesson file");
}

TEST_F(HandoutTest, EveryErrorOfABadLessonIsPrinted) {
    const std::string bad = std::string(SHADELAB_TEST_DATA) + "/lessons/bad/several_errors.toml";
    const auto check = shadelab({"check-lesson", bad});
    const auto r = shadelab({"handout", bad, "--out", "out"});
    EXPECT_EQ(r.exit_code, 2);
    const auto lines = split_lines(r.err);
    EXPECT_GT(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines.size(), split_lines(check.err).size()) << r.err << "\nvs check-lesson:\n" << check.err;
    for (const auto& line : lines) EXPECT_EQ(line.rfind("shadelab handout: " + bad + ":", 0), 0u) << line;
    EXPECT_EQ(outputs(), std::set<std::string>{});
}

// Links and images reached the HTML unfiltered; the CSP meta tag was the only guard.
TEST_F(HandoutTest, OnlySafeLinksAndLocalImagesReachTheHandout) {
    make_input_folder("figures");
    write_input("figures/n.png", read_file(std::string(SHADELAB_SOURCE_DIR) + "/tests/golden/cube_flat.png"));
    write_input("figures/fake.png", "not an image");
    write_input("links.toml", R"toml(title = "Links"
[[step]]
title = "Where to go"
text = """
[web](https://example.org/a?b=1&c=2) [plain](http://example.org) [mail](mailto:ann@example.org) [up](#step-1)
[js](javascript:alert(1)) [JS](JaVaScRiPt:alert(2)) [vb](vbscript:msgbox) [html](data:text/html,<b>x</b>)
[entity](&#106;avascript:alert(3)) <javascript:alert(4)> [relative](other.html)

![local](figures/n.png) ![far](https://example.org/x.png) ![near](//cdn.example.org/x.png)
![fake](figures/fake.png) ![out](../x.png) ![gone](figures/gone.png)
"""
)toml");
    const auto r = shadelab({"handout", "links.toml", "--out", "out", "--size", "32x24"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string html = read_file(path("out/links.html"));
    for (const char* kept : {"href=\"https://example.org/a?b=1&amp;c=2\"", "href=\"http://example.org\"",
                             "href=\"mailto:ann@example.org\"", "href=\"#step-1\""})
        EXPECT_NE(html.find(kept), std::string::npos) << kept;
    for (const char* gone : {"\"javascript", "\"JaVaScRiPt", "\"vbscript", "\"data:text", "\"other.html",
                             "example.org/x.png", "cdn.example.org"})
        EXPECT_EQ(html.find(gone), std::string::npos) << gone;
    EXPECT_NE(html.find("<a>js</a>"), std::string::npos) << "a dropped link keeps its text";
    EXPECT_NE(html.find("<a>javascript:alert(4)</a>"), std::string::npos) << "an autolink too, as inert text";
    EXPECT_EQ(count(html, "data:image/png;base64,"), 2u) << "the step's picture and figures/n.png";
    EXPECT_EQ(count(html, "<img"), 2u);
    const std::string warning = "shadelab handout: warning: links.toml: step 1: ";
    const std::string link_note = " is not kept (a handout keeps http, https, mailto and #fragment links)";
    EXPECT_EQ(split_lines(r.err),
              (std::vector<std::string>{
                  warning + "the link 'javascript:alert(1)'" + link_note,
                  warning + "the link 'JaVaScRiPt:alert(2)'" + link_note,
                  warning + "the link 'vbscript:msgbox'" + link_note,
                  warning + "the link 'data:text/html,<b>x</b>'" + link_note,
                  warning + "the link 'javascript:alert(3)'" + link_note,
                  warning + "the link 'javascript:alert(4)'" + link_note,
                  warning + "the link 'other.html'" + link_note,
                  warning + "the image 'https://example.org/x.png' is not in the handout: a handout embeds only "
                            "image files from the lesson's folder, and fetches nothing",
                  warning + "the image '//cdn.example.org/x.png' is not in the handout: a handout embeds only image "
                            "files from the lesson's folder, and fetches nothing",
                  warning + "the image 'figures/fake.png' is not in the handout: it is not a PNG, JPEG, GIF or WebP "
                            "image",
                  warning + "the image '../x.png' is not in the handout: it leaves the lesson's folder (image paths "
                            "must stay inside the folder of the lesson file)",
                  warning + "the image 'figures/gone.png' is not in the handout: it does not exist (image paths are "
                            "relative to the lesson's folder)",
              }));
}

TEST_F(HandoutTest, AFullDiskLeavesNoFolderBehind) {
    // The write fails as on a full disk (EFBIG under a file size limit of 1 KiB; the signal it
    // would raise is ignored, as a shell's trap leaves it for exec).
    const auto r = run_process(
        "/bin/bash",
        {"-c", "trap '' XFSZ; ulimit -f 1; exec \"$0\" handout lesson.toml --out out/deeper", SHADELAB_EXE}, dir());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("out/deeper/lesson.html: cannot write (write): File too large"), std::string::npos) << r.err;
    EXPECT_EQ(outputs(), std::set<std::string>{});
}

}  // namespace shadelab::test
