// Lesson Markdown in the pane (ui/markdown_blocks.h, ui/markdown_layout.h): any text becomes
// blocks, and their runs wrap at any width, never a crash; on each line the pieces follow each
// other without a gap or an overlap, and the line is as wide as they are together.
#include "fuzz_check.h"
#include "ui/markdown_blocks.h"
#include "ui/markdown_layout.h"

using namespace shadelab;
using namespace shadelab::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const float width = float(data[0] % 64) * 4.0f;  // 0 to 252 "pixels": from every word alone to most on a line
    const std::vector<MarkdownBlock> blocks = parse_markdown_blocks(as_text(data + 1, size - 1));
    const MeasureText measure = [](const TextRun& run, std::string_view text) {
        return float(text.size()) * (run.code ? 8.0f : run.strong ? 7.0f : 6.0f);  // widths as the fonts differ
    };
    for (const MarkdownBlock& block : blocks)
        for (const LaidOutLine& line : wrap_runs(block.runs, width, measure)) {
            float x = 0.0f;
            for (const PlacedText& piece : line.pieces) {
                require(piece.run < block.runs.size(), "a piece names its run");
                require(!piece.text.empty(), "a piece has text");
                require(piece.x == x, "a piece starts where the one before it ended", piece.text);
                x = piece.x + piece.width;
            }
            require(line.width == x, "a line is as wide as its pieces");
        }
    return 0;
}
