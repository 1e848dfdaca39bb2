#include "ui/markdown_blocks.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <md4c.h>

namespace shadelab {

namespace {

struct ListFrame {
    bool ordered = false;
    unsigned next_number = 1;
    char delimiter = '.';
    bool tight = false;
};

void append_utf8(std::string& out, std::uint32_t codepoint) {
    if (codepoint == 0 || codepoint > 0x10FFFF || (codepoint >= 0xD800 && codepoint <= 0xDFFF)) codepoint = 0xFFFD;
    if (codepoint < 0x80) {
        out += char(codepoint);
    } else if (codepoint < 0x800) {
        out += char(0xC0 | (codepoint >> 6));
        out += char(0x80 | (codepoint & 0x3F));
    } else if (codepoint < 0x10000) {
        out += char(0xE0 | (codepoint >> 12));
        out += char(0x80 | ((codepoint >> 6) & 0x3F));
        out += char(0x80 | (codepoint & 0x3F));
    } else {
        out += char(0xF0 | (codepoint >> 18));
        out += char(0x80 | ((codepoint >> 12) & 0x3F));
        out += char(0x80 | ((codepoint >> 6) & 0x3F));
        out += char(0x80 | (codepoint & 0x3F));
    }
}

// "&amp;", "&#945;", "&#x3B1;" as UTF-8. md4c reports entities verbatim; the few named ones a
// lesson is likely to use are known, any other is shown as written.
std::string decode_entity(std::string_view entity) {
    if (entity.size() >= 4 && entity[1] == '#') {
        const bool hex = entity[2] == 'x' || entity[2] == 'X';
        std::uint32_t value = 0;
        for (std::size_t i = hex ? 3 : 2; i + 1 < entity.size(); ++i) {
            const char c = entity[i];
            const int digit = c >= '0' && c <= '9'          ? c - '0'
                              : hex && c >= 'a' && c <= 'f' ? c - 'a' + 10
                              : hex && c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                            : -1;
            if (digit < 0) return std::string(entity);
            value = std::min<std::uint32_t>(value * (hex ? 16u : 10u) + std::uint32_t(digit), 0x110000);
        }
        std::string out;
        append_utf8(out, value);
        return out;
    }
    struct Named {
        std::string_view name;
        std::string_view text;
    };
    static constexpr Named kNamed[] = {
        {"&amp;", "&"},       {"&lt;", "<"},          {"&gt;", ">"},         {"&quot;", "\""},      {"&apos;", "'"},
        {"&nbsp;", "\u00A0"}, {"&middot;", "\u00B7"}, {"&times;", "\u00D7"}, {"&alpha;", "\u03B1"},
    };
    for (const Named& n : kNamed)
        if (entity == n.name) return std::string(n.text);
    return std::string(entity);
}

std::string_view bullet_for_depth(std::size_t depth) {
    if (depth <= 1) return "\u2022";  // •
    if (depth == 2) return "\u25E6";  // ◦
    return "\u2023";                  // ‣
}

class BlockBuilder {
public:
    std::vector<MarkdownBlock> blocks;
    MD_SIZE document_size = 0;  // of the Markdown being parsed

    void enter_block(MD_BLOCKTYPE type, void* detail) {
        switch (type) {
            case MD_BLOCK_QUOTE:
                close_leaf();
                ++quote_depth_;
                break;
            case MD_BLOCK_UL: {
                close_leaf();
                const auto* ul = static_cast<const MD_BLOCK_UL_DETAIL*>(detail);
                lists_.push_back(ListFrame{false, 1, '.', ul->is_tight != 0});
                break;
            }
            case MD_BLOCK_OL: {
                close_leaf();
                const auto* ol = static_cast<const MD_BLOCK_OL_DETAIL*>(detail);
                lists_.push_back(ListFrame{true, ol->start, ol->mark_delimiter, ol->is_tight != 0});
                break;
            }
            case MD_BLOCK_LI:
                close_leaf();
                if (!lists_.empty()) {
                    ListFrame& list = lists_.back();
                    pending_marker_ = list.ordered ? std::to_string(list.next_number++) + list.delimiter
                                                   : std::string(bullet_for_depth(lists_.size()));
                }
                break;
            case MD_BLOCK_HR:
                close_leaf();
                open_leaf(BlockKind::Rule);
                close_leaf();
                break;
            case MD_BLOCK_H:
                open_leaf(BlockKind::Heading);
                blocks.back().heading_level = int(static_cast<const MD_BLOCK_H_DETAIL*>(detail)->level);
                break;
            case MD_BLOCK_CODE: open_leaf(BlockKind::CodeBlock); break;
            case MD_BLOCK_P:
            case MD_BLOCK_HTML: open_leaf(BlockKind::Paragraph); break;
            default: break;  // the document, and tables (not enabled)
        }
    }

    void leave_block(MD_BLOCKTYPE type) {
        switch (type) {
            case MD_BLOCK_QUOTE:
                close_leaf();
                if (quote_depth_ > 0) --quote_depth_;
                break;
            case MD_BLOCK_UL:
            case MD_BLOCK_OL:
                close_leaf();
                if (!lists_.empty()) lists_.pop_back();
                break;
            case MD_BLOCK_LI:
                close_leaf();
                if (!pending_marker_.empty()) {
                    open_leaf(BlockKind::Paragraph);
                    close_leaf();
                }  // an empty item
                break;
            case MD_BLOCK_CODE:
                if (in_leaf_ && !blocks.back().runs.empty()) {
                    std::string& text = blocks.back().runs.back().text;
                    while (!text.empty() && text.back() == '\n') text.pop_back();
                }
                close_leaf();
                break;
            case MD_BLOCK_H:
            case MD_BLOCK_P:
            case MD_BLOCK_HTML: close_leaf(); break;
            default: break;
        }
    }

    void enter_span(MD_SPANTYPE type, void* detail) {
        switch (type) {
            case MD_SPAN_STRONG: ++strong_; break;
            case MD_SPAN_EM: ++emphasis_; break;
            case MD_SPAN_CODE: ++code_; break;
            case MD_SPAN_A: {
                const MD_ATTRIBUTE& href = static_cast<const MD_SPAN_A_DETAIL*>(detail)->href;
                links_.emplace_back(href.text ? std::string(href.text, href.size) : std::string());
                break;
            }
            default: break;  // images show their alt text as plain text
        }
    }

    void leave_span(MD_SPANTYPE type) {
        switch (type) {
            case MD_SPAN_STRONG:
                if (strong_ > 0) --strong_;
                break;
            case MD_SPAN_EM:
                if (emphasis_ > 0) --emphasis_;
                break;
            case MD_SPAN_CODE:
                if (code_ > 0) --code_;
                break;
            case MD_SPAN_A:
                if (!links_.empty()) links_.pop_back();
                break;
            default: break;
        }
    }

    void text(MD_TEXTTYPE type, std::string_view text) {
        switch (type) {
            case MD_TEXT_BR: append("\n", /*hard_break=*/true); break;
            case MD_TEXT_SOFTBR: append(" "); break;
            case MD_TEXT_NULLCHAR: append("\uFFFD"); break;
            case MD_TEXT_ENTITY: append(decode_entity(text)); break;
            case MD_TEXT_CODE: {
                std::string expanded;  // DejaVu has no tab glyph
                for (char c : text) expanded += c == '\t' ? std::string("    ") : std::string(1, c);
                append(expanded);
                break;
            }
            default: append(text); break;
        }
    }

private:
    std::vector<ListFrame> lists_;
    std::string pending_marker_;
    int quote_depth_ = 0;
    bool in_leaf_ = false;
    int strong_ = 0, emphasis_ = 0, code_ = 0;
    std::vector<std::string> links_;

    void open_leaf(BlockKind kind) {
        close_leaf();
        MarkdownBlock block;
        block.kind = kind;
        block.list_depth = int(lists_.size());
        block.quote_depth = quote_depth_;
        block.tight = !lists_.empty() && lists_.back().tight;
        block.marker = std::move(pending_marker_);
        pending_marker_.clear();
        blocks.push_back(std::move(block));
        in_leaf_ = true;
    }

    void close_leaf() { in_leaf_ = false; }

    void append(std::string_view text, bool hard_break = false) {
        if (!in_leaf_) open_leaf(BlockKind::Paragraph);  // the text of a tight list item has no <p>
        MarkdownBlock& block = blocks.back();
        TextRun run;
        run.text = std::string(text);
        run.strong = strong_ > 0;
        run.emphasis = emphasis_ > 0;
        run.code = code_ > 0 || block.kind == BlockKind::CodeBlock;
        run.link = !links_.empty();
        if (run.link) run.url = links_.back();
        if (!block.runs.empty() && !hard_break && block.runs.back().text != "\n") {
            TextRun& last = block.runs.back();
            if (last.strong == run.strong && last.emphasis == run.emphasis && last.code == run.code &&
                last.link == run.link && last.url == run.url) {
                last.text += run.text;
                return;
            }
        }
        block.runs.push_back(std::move(run));
    }
};

}  // namespace

unsigned lesson_markdown_flags() { return MD_DIALECT_COMMONMARK | MD_FLAG_NOHTML; }

std::vector<MarkdownBlock> parse_markdown_blocks(std::string_view markdown) {
    BlockBuilder builder;
    MD_PARSER parser{};
    parser.abi_version = 0;
    parser.flags = lesson_markdown_flags();
    parser.enter_block = [](MD_BLOCKTYPE type, void* detail, void* user) {
        static_cast<BlockBuilder*>(user)->enter_block(type, detail);
        return 0;
    };
    parser.leave_block = [](MD_BLOCKTYPE type, void*, void* user) {
        static_cast<BlockBuilder*>(user)->leave_block(type);
        return 0;
    };
    parser.enter_span = [](MD_SPANTYPE type, void* detail, void* user) {
        static_cast<BlockBuilder*>(user)->enter_span(type, detail);
        return 0;
    };
    parser.leave_span = [](MD_SPANTYPE type, void*, void* user) {
        static_cast<BlockBuilder*>(user)->leave_span(type);
        return 0;
    };
    parser.text = [](MD_TEXTTYPE type, const MD_CHAR* text, MD_SIZE size, void* user) {
        auto* parsing = static_cast<BlockBuilder*>(user);
        // No text is longer than its document. md4c 0.4.8 once gave a size read from uninitialised
        // memory (3.2 GB; seen once by fuzz_markdown, not reproducible alone): stop there.
        if (size > parsing->document_size) return 1;
        parsing->text(type, std::string_view(text, size));
        return 0;
    };
    // md4c takes an unsigned size; lesson texts are far below 4 GiB, longer input is cut.
    const auto size = MD_SIZE(std::min<std::size_t>(markdown.size(), UINT_MAX));
    builder.document_size = size;
    md_parse(markdown.data(), size, &parser, &builder);  // fails when out of memory or stopped: keep what was built
    return std::move(builder.blocks);
}

std::string plain_text(const MarkdownBlock& block) {
    std::string text;
    for (const TextRun& run : block.runs) text += run.text;
    return text;
}

}  // namespace shadelab
