// The handout of a lesson as one self-contained HTML page (inline CSS, images as data: URIs, no
// script): title and summary; each step's number, title, text (Markdown as HTML) and check, beside
// its screenshot; then the answer key (the hints, the answers and their explanations), so that
// students can try first. Laid out for A4 or Letter paper (@page), several steps to a page.
#pragma once
#include "cli/html_urls.h"
#include "lessons/lesson.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

enum class Paper { A4, Letter };
// "a4" or "letter", the words of --paper.
std::optional<Paper> parse_paper(const std::string& word);

// On paper each step's picture is this wide, beside its text: two or three steps share a page.
constexpr double kPrintedPictureWidthMm = 64.0;
// The smallest text in a picture (the numbers drawn in the view) is at least this large on paper.
constexpr double kSmallestPrintedTextPt = 6.5;
// The UI scale that prints the smallest text of a picture image_width pixels wide at
// kSmallestPrintedTextPt, the picture kPrintedPictureWidthMm wide (within the UI scale's range).
float printed_ui_scale(int image_width);

struct HandoutContent {
    const Lesson& lesson;
    std::vector<std::string> step_pngs;  // one encoded PNG per step (core/png_io.h encode_png)
    glm::ivec2 image_size{800, 600};     // their size in pixels
    bool teacher_notes = false;          // include each step's teacher notes
    ImageEmbedder embed_image;           // the images of the steps' Markdown (html_urls.h)
    Paper paper = Paper::A4;             // the @page size
};

// Every link and image the Markdown names passes filter_urls (html_urls.h): one line in notes,
// "step 2: the link ... is not kept (...)", for each one taken out.
std::string handout_html(const HandoutContent& content, std::vector<std::string>& notes);

// "A", "B", ... "Z", "AA", ...: the letter of the answer at index.
std::string answer_letter(std::size_t index);

}  // namespace shadelab
