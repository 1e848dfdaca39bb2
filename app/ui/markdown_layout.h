// Word wrapping across styled text runs, without ImGui: the runs of one Markdown block are cut
// into words and spaces and placed line by line within a width, with the widths measured by the
// caller (each run has its own font). A word is never broken unless it alone is wider than a line;
// a word may be made of several runs ("**n·h**," is one word), and the space between two runs is
// kept. Text is UTF-8: a cut only ever falls between code points.
#pragma once
#include "ui/markdown_blocks.h"

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// The width of text drawn in run's style.
using MeasureText = std::function<float(const TextRun& run, std::string_view text)>;

struct PlacedText {
    std::size_t run = 0;  // index into the runs laid out
    std::string text;
    float x = 0.0f;  // from the start of the line
    float width = 0.0f;
};

struct LaidOutLine {
    std::vector<PlacedText> pieces;  // left to right; may be empty (an empty line of a code block)
    float width = 0.0f;
};

// "\n" in a run (a hard break, or a code block's line end) always starts a new line; the spaces
// at a wrap are dropped, spaces after a hard break are kept (code indentation). Empty runs give
// no lines.
std::vector<LaidOutLine> wrap_runs(const std::vector<TextRun>& runs, float max_width, const MeasureText& measure);

// The byte length of the UTF-8 sequence that starts with lead (1 for a stray continuation byte).
std::size_t utf8_sequence_length(unsigned char lead);

}  // namespace shadelab
