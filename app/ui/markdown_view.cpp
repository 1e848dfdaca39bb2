// Sections: the look (colours and spacing, in units of the text font's size so that the UI scale
// carries over); choosing a run's font; drawing one block (its lines, code backgrounds, link
// underlines, list marker, quote bars); the block loop with its vertical spacing.
#include "ui/markdown_view.h"

#include "ui/markdown_blocks.h"
#include "ui/markdown_layout.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

// The look.
constexpr ImU32 kCodeColor = IM_COL32(240, 190, 140, 255);  // warm, apart from the grey text
constexpr ImU32 kCodeBackground = IM_COL32(255, 255, 255, 22);
constexpr ImU32 kCodeBlockBackground = IM_COL32(0, 0, 0, 90);
constexpr ImU32 kLinkColor = IM_COL32(110, 175, 255, 255);
constexpr ImU32 kQuoteBarColor = IM_COL32(120, 130, 150, 200);
constexpr ImU32 kRuleColor = IM_COL32(120, 120, 130, 160);
constexpr ImU32 kMarkerColor = IM_COL32(175, 180, 190, 255);

struct Metrics {
    float em;             // the text font's size
    float line_spacing;   // line height / font size
    float paragraph_gap;  // between blocks
    float tight_gap;      // between the items of a tight list
    float list_indent;    // per list level, at least (wider markers widen their level)
    float marker_gap;     // between a list marker and its item's text
    float quote_indent;   // per quote level
    float code_padding;   // inside a code block
};

Metrics metrics_for(const UiFonts& fonts) {
    const float em = fonts.text ? fonts.text->FontSize : ImGui::GetFontSize();
    return Metrics{em, 1.3f, 0.65f * em, 0.2f * em, 1.5f * em, 0.45f * em, 1.1f * em, 0.45f * em};
}

ImFont* or_text(ImFont* font, const UiFonts& fonts) {
    if (font) return font;
    return fonts.text ? fonts.text : ImGui::GetFont();
}

ImFont* font_for(const TextRun& run, const MarkdownBlock& block, const UiFonts& fonts) {
    if (run.code) return or_text(fonts.mono, fonts);
    if (block.kind == BlockKind::Heading) {
        if (block.heading_level == 1) return or_text(fonts.heading, fonts);
        if (block.heading_level == 2) return or_text(fonts.heading2, fonts);
        return or_text(fonts.bold, fonts);
    }
    if (run.strong && run.emphasis) return or_text(fonts.bold_italic ? fonts.bold_italic : fonts.bold, fonts);
    if (run.strong) return or_text(fonts.bold, fonts);
    if (run.emphasis) return or_text(fonts.italic, fonts);
    return or_text(fonts.text, fonts);
}

float text_width(ImFont* font, std::string_view text) {
    return font->CalcTextSizeA(font->FontSize, 1e30f, 0.0f, text.data(), text.data() + text.size()).x;
}

// Draws one block with its top-left at origin, within width; returns its height.
float draw_block(const MarkdownBlock& block, ImVec2 origin, float width, const UiFonts& fonts, const Metrics& m) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImU32 text_color = ImGui::GetColorU32(ImGuiCol_Text);
    if (block.kind == BlockKind::Rule) {
        const float y = origin.y + 0.5f * m.em;
        list->AddLine(ImVec2(origin.x, y), ImVec2(origin.x + width, y), kRuleColor, 1.0f);
        return m.em;
    }
    const bool code_block = block.kind == BlockKind::CodeBlock;
    const float inset = code_block ? m.code_padding : 0.0f;
    const MeasureText measure = [&](const TextRun& run, std::string_view text) {
        return text_width(font_for(run, block, fonts), text);
    };
    const std::vector<LaidOutLine> lines = wrap_runs(block.runs, std::max(1.0f, width - 2.0f * inset), measure);

    // Line height from the largest font in the block, so that a paragraph's lines are evenly spaced.
    float font_size = 0.0f, ascent = 0.0f;
    for (const TextRun& run : block.runs) {
        ImFont* font = font_for(run, block, fonts);
        font_size = std::max(font_size, font->FontSize);
        ascent = std::max(ascent, font->Ascent);
    }
    if (block.runs.empty()) {
        ImFont* font = font_for(TextRun{}, block, fonts);
        font_size = font->FontSize;
        ascent = font->Ascent;
    }
    const float line_height = std::round(font_size * (code_block ? 1.2f : m.line_spacing));
    const float leading = std::round(0.5f * (line_height - font_size));
    const float height = float(std::max<std::size_t>(lines.size(), 1)) * line_height + 2.0f * inset;

    if (code_block)
        list->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), kCodeBlockBackground, 0.3f * m.em);
    if (!block.marker.empty()) {
        ImFont* font = or_text(fonts.text, fonts);
        const float marker_width = text_width(font, block.marker);
        const ImVec2 at(origin.x - m.marker_gap - marker_width, origin.y + leading + ascent - font->Ascent);
        list->AddText(font, font->FontSize, at, kMarkerColor, block.marker.c_str());
    }
    for (std::size_t l = 0; l < lines.size(); ++l) {
        const float top = origin.y + inset + float(l) * line_height;
        for (const PlacedText& piece : lines[l].pieces) {
            const TextRun& run = block.runs[piece.run];
            ImFont* font = font_for(run, block, fonts);
            const float x = origin.x + inset + piece.x;
            const float y = top + leading + ascent - font->Ascent;  // baselines line up across fonts
            ImU32 color = run.link ? kLinkColor : text_color;
            if (run.code && !code_block) {
                color = kCodeColor;
                // The background reaches a little past the text, into the neighbouring spaces.
                const float pad = 0.15f * m.em;
                const ImVec2 min(x - pad, y - 0.05f * m.em),
                    max(x + piece.width + pad, y + font->FontSize + 0.1f * m.em);
                list->AddRectFilled(min, max, kCodeBackground, 0.25f * m.em);
            } else if (code_block) {
                color = kCodeColor;
            }
            list->AddText(font, font->FontSize, ImVec2(x, y), color, piece.text.data(),
                          piece.text.data() + piece.text.size());
            if (run.link) {
                const float underline = y + font->Ascent + 1.5f;
                list->AddLine(ImVec2(x, underline), ImVec2(x + piece.width, underline), kLinkColor, 1.0f);
                if (!run.url.empty() && ImGui::IsWindowHovered() &&
                    ImGui::IsMouseHoveringRect(ImVec2(x, top), ImVec2(x + piece.width, top + line_height)))
                    ImGui::SetTooltip("%s", run.url.c_str());
            }
        }
    }
    return height;
}

// How far the text of each list level starts from the left, levels added up: each level at least
// list_indent, and wide enough for its widest marker ("12." is wider than "1." or "•") so that
// no marker reaches past the left edge.
std::vector<float> list_indents(const std::vector<MarkdownBlock>& blocks, const UiFonts& fonts, const Metrics& m) {
    std::vector<float> level;
    for (const MarkdownBlock& block : blocks) {
        if (block.list_depth <= 0) continue;
        const std::size_t depth = std::size_t(block.list_depth);
        if (level.size() < depth) level.resize(depth, m.list_indent);
        if (!block.marker.empty())
            level[depth - 1] = std::max(
                level[depth - 1], text_width(or_text(fonts.text, fonts), block.marker) + m.marker_gap + 0.15f * m.em);
    }
    for (std::size_t d = 1; d < level.size(); ++d) level[d] += level[d - 1];
    return level;
}

}  // namespace

void draw_markdown(std::string_view markdown, const UiFonts& fonts) {
    const std::vector<MarkdownBlock> blocks = parse_markdown_blocks(markdown);
    if (blocks.empty()) return;
    const Metrics m = metrics_for(fonts);
    const ImVec2 start = ImGui::GetCursorScreenPos();
    const float width = std::max(ImGui::GetContentRegionAvail().x, 4.0f * m.em);
    ImDrawList* list = ImGui::GetWindowDrawList();
    const std::vector<float> list_indent = list_indents(blocks, fonts, m);

    float y = start.y;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const MarkdownBlock& block = blocks[b];
        if (b > 0) {
            const MarkdownBlock& previous = blocks[b - 1];
            float gap = m.paragraph_gap;
            if (previous.tight && block.list_depth > 0 && (block.tight || block.marker.empty())) gap = m.tight_gap;
            if (block.kind == BlockKind::Heading) gap = (block.heading_level <= 2 ? 1.2f : 0.9f) * m.em;
            else if (previous.kind == BlockKind::Heading) gap = 0.35f * m.em;
            // A quote's bar runs on through the gap between two of its blocks.
            const int shared_quote = std::min(previous.quote_depth, block.quote_depth);
            for (int q = 0; q < shared_quote; ++q) {
                const float x = start.x + float(q) * m.quote_indent + 0.15f * m.em;
                list->AddRectFilled(ImVec2(x, y), ImVec2(x + 0.2f * m.em, y + gap), kQuoteBarColor);
            }
            y += std::round(gap);
        }
        const float indent = float(block.quote_depth) * m.quote_indent +
                             (block.list_depth > 0 ? list_indent[std::size_t(block.list_depth) - 1] : 0.0f);
        const ImVec2 origin(start.x + indent, y);
        const float height = draw_block(block, origin, width - indent, fonts, m);
        for (int q = 0; q < block.quote_depth; ++q) {
            const float x = start.x + float(q) * m.quote_indent + 0.15f * m.em;
            list->AddRectFilled(ImVec2(x, y), ImVec2(x + 0.2f * m.em, y + height), kQuoteBarColor);
        }
        y += height;
    }
    // Reserve the space, so the next widget comes below and the window's scrolling knows the height.
    ImGui::SetCursorScreenPos(start);
    ImGui::Dummy(ImVec2(width, y - start.y));
}

}  // namespace shadelab
