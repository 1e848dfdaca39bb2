// Lesson Markdown as blocks and styled runs (ui/markdown_blocks.h), and the word wrapping across
// runs (ui/markdown_layout.h), without GL: the structure that markdown_view draws.
#include "lessons/lesson_parser.h"
#include "ui/markdown_blocks.h"
#include "ui/markdown_layout.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using namespace shadelab;

namespace {

TextRun styled(std::string text, bool strong, bool emphasis = false, bool code = false, std::string url = "") {
    TextRun run;
    run.text = std::move(text);
    run.strong = strong;
    run.emphasis = emphasis;
    run.code = code;
    run.link = !url.empty();
    run.url = std::move(url);
    return run;
}
TextRun plain(std::string text) { return styled(std::move(text), false); }

// Every code point is one unit wide, so widths can be read off the text.
float code_points(const TextRun&, std::string_view text) {
    float n = 0;
    for (char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1.0f : 0.0f;
    return n;
}

std::vector<std::string> line_texts(const std::vector<LaidOutLine>& lines) {
    std::vector<std::string> texts;
    for (const LaidOutLine& line : lines) {
        std::string text;
        for (const PlacedText& piece : line.pieces) text += piece.text;
        texts.push_back(text);
    }
    return texts;
}

}  // namespace

TEST(MarkdownBlocks, EmptyAndBlankInputGiveNoBlocks) {
    EXPECT_TRUE(parse_markdown_blocks("").empty());
    EXPECT_TRUE(parse_markdown_blocks("  \n\n \t\n").empty());
}

TEST(MarkdownBlocks, HeadingsKeepTheirLevel) {
    const auto blocks = parse_markdown_blocks("# One\n\n## Two\n\n### Three\n\nBody.");
    ASSERT_EQ(blocks.size(), 4u);
    for (int level = 1; level <= 3; ++level) {
        EXPECT_EQ(blocks[std::size_t(level - 1)].kind, BlockKind::Heading);
        EXPECT_EQ(blocks[std::size_t(level - 1)].heading_level, level);
    }
    EXPECT_EQ(plain_text(blocks[1]), "Two");
    EXPECT_EQ(blocks[3].kind, BlockKind::Paragraph);
}

TEST(MarkdownBlocks, EmphasisStrongCodeAndLinksAreRuns) {
    const auto blocks = parse_markdown_blocks("A *soft* and **bold** `n·l` [link](https://x.org), ***both***.");
    ASSERT_EQ(blocks.size(), 1u);
    const auto& runs = blocks[0].runs;
    ASSERT_EQ(runs.size(), 11u) << plain_text(blocks[0]);
    EXPECT_EQ(runs[1], (styled("soft", false, true)));
    EXPECT_EQ(runs[3], (styled("bold", true, false)));
    EXPECT_EQ(runs[5], (styled("n·l", false, false, true)));
    EXPECT_EQ(runs[7], (styled("link", false, false, false, "https://x.org")));
    EXPECT_EQ(runs[9], (styled("both", true, true)));
    EXPECT_EQ(runs[0], plain("A "));
    EXPECT_EQ(runs[10], plain("."));
}

TEST(MarkdownBlocks, SoftBreaksAreSpacesAndHardBreaksAreTheirOwnRun) {
    const auto blocks = parse_markdown_blocks("one\ntwo  \nthree\\\nfour");
    ASSERT_EQ(blocks.size(), 1u);
    const auto& runs = blocks[0].runs;
    ASSERT_EQ(runs.size(), 5u);
    EXPECT_EQ(runs[0].text, "one two");
    EXPECT_EQ(runs[1].text, "\n");
    EXPECT_EQ(runs[2].text, "three");
    EXPECT_EQ(runs[3].text, "\n");
    EXPECT_EQ(runs[4].text, "four");
}

TEST(MarkdownBlocks, NestedListsHaveDepthsAndMarkers) {
    const auto blocks = parse_markdown_blocks("- a\n  - b\n    1. c\n    2. d\n- e\n\n3) x\n4) y\n");
    ASSERT_EQ(blocks.size(), 7u);
    const std::vector<std::pair<std::string, int>> expected{{"a", 1}, {"b", 2}, {"c", 3}, {"d", 3},
                                                            {"e", 1}, {"x", 1}, {"y", 1}};
    const std::vector<std::string> markers{"•", "◦", "1.", "2.", "•", "3)", "4)"};
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        EXPECT_EQ(plain_text(blocks[i]), expected[i].first);
        EXPECT_EQ(blocks[i].list_depth, expected[i].second) << i;
        EXPECT_EQ(blocks[i].marker, markers[i]) << i;
        EXPECT_TRUE(blocks[i].tight) << i;
    }
}

TEST(MarkdownBlocks, ALooseItemWithTwoParagraphsMarksOnlyTheFirst) {
    const auto blocks = parse_markdown_blocks("- first\n\n  more\n\n- second\n");
    ASSERT_EQ(blocks.size(), 3u);
    EXPECT_EQ(blocks[0].marker, "•");
    EXPECT_EQ(blocks[1].marker, "");
    EXPECT_EQ(blocks[1].list_depth, 1);
    EXPECT_FALSE(blocks[1].tight);
    EXPECT_EQ(blocks[2].marker, "•");
}

TEST(MarkdownBlocks, CodeBlocksQuotesAndRules) {
    const auto blocks = parse_markdown_blocks("```glsl\nvec3 h = normalize(l + v);\n\tfloat s;\n```\n\n"
                                              "    indented\n\n> quoted *text*\n>\n> > deeper\n\n---\n");
    ASSERT_EQ(blocks.size(), 5u);
    EXPECT_EQ(blocks[0].kind, BlockKind::CodeBlock);
    ASSERT_EQ(blocks[0].runs.size(), 1u);
    EXPECT_EQ(blocks[0].runs[0].text, "vec3 h = normalize(l + v);\n    float s;");
    EXPECT_TRUE(blocks[0].runs[0].code);
    EXPECT_EQ(blocks[1].kind, BlockKind::CodeBlock);
    EXPECT_EQ(plain_text(blocks[1]), "indented");
    EXPECT_EQ(blocks[2].quote_depth, 1);
    EXPECT_EQ(plain_text(blocks[2]), "quoted text");
    EXPECT_EQ(blocks[3].quote_depth, 2);
    EXPECT_EQ(blocks[4].kind, BlockKind::Rule);
}

TEST(MarkdownBlocks, UnicodeAndEntitiesComeThroughAsUtf8) {
    const auto blocks = parse_markdown_blocks("α′ ≈ 4α, M⁻ᵀ, ½(l+v) &amp; &#945; &#x3B1; &bogus; <b>raw</b>");
    ASSERT_EQ(blocks.size(), 1u);
    EXPECT_EQ(plain_text(blocks[0]), "α′ ≈ 4α, M⁻ᵀ, ½(l+v) & α α &bogus; <b>raw</b>");
}

TEST(MarkdownBlocks, MalformedMarkdownNeverCrashes) {
    const std::vector<std::string> inputs{"**unclosed",
                                          "*a **b* c**",
                                          "```\nno end",
                                          "[link](",
                                          "- \n-\n  -",
                                          "> > >",
                                          "#",
                                          "&#99999999;",
                                          "`",
                                          std::string("nul\0byte", 8),
                                          "\xff\xfe broken utf-8 \xe2\x82",
                                          std::string(300, '>'),
                                          std::string(200, '[') + std::string(200, ']'),
                                          std::string(500, '*'),
                                          "1.\n2.\n\n\n1)"};
    for (const std::string& input : inputs) {
        const auto blocks = parse_markdown_blocks(input);
        for (const auto& block : blocks) {
            (void)plain_text(block);
            (void)wrap_runs(block.runs, 5.0f, code_points);
        }
    }
    EXPECT_EQ(plain_text(parse_markdown_blocks("**unclosed").at(0)), "**unclosed");
}

TEST(MarkdownBlocks, EveryShippedLessonTextParses) {
    std::size_t lessons = 0, list_items = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/lessons")) {
        if (entry.path().extension() != ".toml") continue;
        const auto loaded = load_lesson(entry.path());
        ASSERT_TRUE(loaded.lesson) << entry.path();
        ++lessons;
        for (const Step& step : loaded.lesson->steps) {
            const auto blocks = parse_markdown_blocks(step.text);
            EXPECT_FALSE(blocks.empty()) << entry.path() << ": " << step.title;
            for (const auto& block : blocks) list_items += block.marker.empty() ? 0 : 1;
        }
    }
    EXPECT_GT(lessons, 0u);
    EXPECT_GT(list_items, 5u) << "the lessons have bullet and numbered lists";
}

TEST(MarkdownLayout, WrapsAtSpacesAndDropsTheSpaceAtTheWrap) {
    const auto lines = wrap_runs({plain("one two three four")}, 9.0f, code_points);
    EXPECT_EQ(line_texts(lines), (std::vector<std::string>{"one two", "three", "four"}));
    EXPECT_EQ(lines[0].width, 7.0f);
}

TEST(MarkdownLayout, AWordMadeOfSeveralRunsIsNotBroken) {
    // "**n·h**," then a space: the comma belongs to the bold word before it.
    const std::vector<TextRun> runs{plain("aaaa "), styled("n·h", true), plain(", b")};
    const auto lines = wrap_runs(runs, 7.0f, code_points);
    EXPECT_EQ(line_texts(lines), (std::vector<std::string>{"aaaa", "n·h, b"}));
    ASSERT_EQ(lines[1].pieces.size(), 2u);
    EXPECT_EQ(lines[1].pieces[0].run, 1u);
    EXPECT_EQ(lines[1].pieces[1].x, 3.0f) << "widths are counted in code points, not bytes";
}

TEST(MarkdownLayout, TheSpaceBetweenTwoRunsIsKept) {
    const std::vector<TextRun> runs{styled("bold", true), plain(" "), styled("code", false, false, true)};
    const auto lines = wrap_runs(runs, 100.0f, code_points);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(line_texts(lines)[0], "bold code");
    EXPECT_EQ(lines[0].pieces.back().x, 5.0f);
}

TEST(MarkdownLayout, AnOverlongWordIsCutBetweenCodePoints) {
    const auto lines = wrap_runs({plain("ab ααααααα")}, 3.0f, code_points);
    EXPECT_EQ(line_texts(lines), (std::vector<std::string>{"ab", "ααα", "ααα", "α"}));
}

TEST(MarkdownLayout, HardBreaksStartLinesAndKeepIndentation) {
    const auto lines = wrap_runs({styled("if (x)\n    y;\n\nz", false, false, true)}, 80.0f, code_points);
    EXPECT_EQ(line_texts(lines), (std::vector<std::string>{"if (x)", "    y;", "", "z"}));
    EXPECT_TRUE(wrap_runs({}, 10.0f, code_points).empty());
}
