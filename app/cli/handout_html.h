// The handout of a lesson as one self-contained HTML page (inline CSS, images as data: URIs, no
// script): title and summary; each step's number, title, text (Markdown as HTML) and check, beside
// its screenshot; then the answer key, so that students can try first. Printable (@media print).
#pragma once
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
};

std::string handout_html(const HandoutContent& content);

// "A", "B", ... "Z", "AA", ...: the letter of the answer at index.
std::string answer_letter(std::size_t index);

}  // namespace shadelab
