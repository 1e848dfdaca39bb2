#include "ui/markdown_layout.h"

#include <algorithm>

namespace shadelab {

namespace {

enum class AtomKind { Word, Space, Break };

// A piece of one run: a word part, a run of spaces, or a line break.
struct Atom {
    AtomKind kind;
    std::size_t run;
    std::string_view text;
};

std::vector<Atom> split_into_atoms(const std::vector<TextRun>& runs) {
    std::vector<Atom> atoms;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const std::string_view text = runs[r].text;
        std::size_t i = 0;
        while (i < text.size()) {
            if (text[i] == '\n') {
                atoms.push_back({AtomKind::Break, r, text.substr(i, 1)});
                ++i;
                continue;
            }
            const bool space = text[i] == ' ';
            std::size_t end = i;
            while (end < text.size() && text[end] != '\n' && (text[end] == ' ') == space) ++end;
            atoms.push_back({space ? AtomKind::Space : AtomKind::Word, r, text.substr(i, end - i)});
            i = end;
        }
    }
    return atoms;
}

class LineBuilder {
public:
    LineBuilder(float max_width, const std::vector<TextRun>& runs, const MeasureText& measure)
        : max_width_(max_width), runs_(runs), measure_(measure) {}

    std::vector<LaidOutLine> lines;

    float x() const { return lines.empty() ? 0.0f : lines.back().width; }
    float measure(const Atom& atom) const { return measure_(runs_[atom.run], atom.text); }
    bool fits(float width) const { return x() + width <= max_width_; }

    void new_line() { lines.emplace_back(); }
    void ensure_line() {
        if (lines.empty()) new_line();
    }

    void place(std::size_t run, std::string_view text, float width) {
        ensure_line();
        LaidOutLine& line = lines.back();
        if (!line.pieces.empty() && line.pieces.back().run == run) {  // one draw call per style
            line.pieces.back().text += text;
            line.pieces.back().width += width;
        } else {
            line.pieces.push_back(PlacedText{run, std::string(text), line.width, width});
        }
        line.width += width;
    }

    // A word wider than the whole line: cut it between code points, as late as possible.
    void place_cut(const Atom& atom) {
        const std::string_view text = atom.text;
        std::size_t start = 0;
        while (start < text.size()) {
            std::size_t end = start;
            float width = 0.0f;
            while (end < text.size()) {
                const std::size_t next = std::min(text.size(), end + utf8_sequence_length((unsigned char)text[end]));
                const float candidate = measure_(runs_[atom.run], text.substr(start, next - start));
                if (end > start && !fits(candidate)) break;
                if (end == start && !fits(candidate) && x() > 0.0f) break;  // not even one code point: next line
                end = next;
                width = candidate;
            }
            if (end == start) {
                new_line();
                continue;
            }
            place(atom.run, text.substr(start, end - start), width);
            start = end;
            if (start < text.size()) new_line();
        }
    }

private:
    float max_width_;
    const std::vector<TextRun>& runs_;
    const MeasureText& measure_;
};

}  // namespace

std::size_t utf8_sequence_length(unsigned char lead) {
    if (lead >= 0xF0 && lead < 0xF8) return 4;
    if (lead >= 0xE0) return lead < 0xF0 ? 3 : 1;
    if (lead >= 0xC0) return 2;
    return 1;
}

std::vector<LaidOutLine> wrap_runs(const std::vector<TextRun>& runs, float max_width, const MeasureText& measure) {
    const std::vector<Atom> atoms = split_into_atoms(runs);
    LineBuilder builder(max_width, runs, measure);
    bool wrapped_line = false;  // the current line began at a wrap: its leading spaces are dropped
    std::vector<Atom> spaces;   // the spaces before the next word, placed only if a word follows
    std::size_t i = 0;
    while (i < atoms.size()) {
        const Atom& atom = atoms[i];
        if (atom.kind == AtomKind::Break) {
            builder.ensure_line();
            builder.new_line();
            spaces.clear();
            wrapped_line = false;
            ++i;
            continue;
        }
        if (atom.kind == AtomKind::Space) {
            spaces.push_back(atom);
            ++i;
            continue;
        }
        // A word: every Word atom up to the next space or break, across runs.
        std::size_t end = i;
        float word_width = 0.0f;
        while (end < atoms.size() && atoms[end].kind == AtomKind::Word) word_width += builder.measure(atoms[end++]);
        float space_width = 0.0f;
        for (const Atom& s : spaces) space_width += builder.measure(s);
        const bool line_has_text = builder.x() > 0.0f;
        if (line_has_text && !builder.fits(space_width + word_width)) {
            builder.new_line();
            wrapped_line = true;
            spaces.clear();
        }
        if (!(wrapped_line && builder.x() == 0.0f))
            for (const Atom& s : spaces) builder.place(s.run, s.text, builder.measure(s));
        spaces.clear();
        for (std::size_t w = i; w < end; ++w) {
            const float width = builder.measure(atoms[w]);
            if (builder.fits(width)) builder.place(atoms[w].run, atoms[w].text, width);
            else {
                builder.place_cut(atoms[w]);
                wrapped_line = true;
            }
        }
        i = end;
    }
    return std::move(builder.lines);
}

}  // namespace shadelab
