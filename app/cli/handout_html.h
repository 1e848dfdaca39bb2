// The handout of a lesson as one self-contained HTML page (inline CSS, images as data: URIs, no
// script): title and summary; each step's number, title, text (Markdown as HTML) and check, beside
// its screenshot; then the answer key, so that students can try first. Printable (@media print).
#pragma once
#include "cli/html_urls.h"
#include "lessons/lesson.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace shadelab {

struct HandoutContent {
    const Lesson& lesson;
    std::vector<std::string> step_pngs;  // one encoded PNG per step (core/png_io.h encode_png)
    glm::ivec2 image_size{800, 600};     // their size in pixels
    bool teacher_notes = false;          // include each step's teacher notes
    ImageEmbedder embed_image;           // the images of the steps' Markdown (html_urls.h)
};

// Every link and image the Markdown names passes filter_urls (html_urls.h): one line in notes,
// "step 2: the link ... is not kept (...)", for each one taken out.
std::string handout_html(const HandoutContent& content, std::vector<std::string>& notes);

// "A", "B", ... "Z", "AA", ...: the letter of the answer at index.
std::string answer_letter(std::size_t index);

}  // namespace shadelab
