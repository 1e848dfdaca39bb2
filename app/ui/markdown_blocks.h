// Lesson Markdown as plain data: md4c parses the text into a flat list of blocks (paragraphs,
// headings, list items, code blocks, rules), each with its styled text runs. Keeping this apart
// from the ImGui drawing (markdown_view.h) lets the tests check the structure without GL.
//
// The dialect is CommonMark with raw HTML turned off (it is shown as text): a lesson is data,
// and the handout (cli/html_text.cpp) parses with the same flags, so both show the same thing.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct TextRun {
    std::string text;       // UTF-8; "\n" alone is a hard line break
    bool strong = false;    // **bold**
    bool emphasis = false;  // *oblique*
    bool code = false;      // `inline code` (or the text of a code block)
    bool link = false;      // [text](url): the text, with url below
    std::string url;
    bool operator==(const TextRun&) const = default;
};

enum class BlockKind { Paragraph, Heading, CodeBlock, Rule };

struct MarkdownBlock {
    BlockKind kind = BlockKind::Paragraph;
    int heading_level = 0;      // 1..6 for headings
    int list_depth = 0;         // how many lists this block is inside (0: none)
    std::string marker;         // "•" or "3." on the first block of a list item, else empty
    int quote_depth = 0;        // how many block quotes this block is inside
    bool tight = false;         // the block belongs to a tight list item: no gap before the next item
    std::vector<TextRun> runs;  // adjacent runs of the same style are merged; a code block has one
};

// The md4c parser flags of that dialect, for every reader of lesson Markdown.
unsigned lesson_markdown_flags();

// Never throws and never fails: any text is some Markdown. Empty or blank input gives no blocks.
std::vector<MarkdownBlock> parse_markdown_blocks(std::string_view markdown);

// The text of all runs of a block, concatenated (for tests and search).
std::string plain_text(const MarkdownBlock& block);

}  // namespace shadelab
