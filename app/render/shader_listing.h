// A shader stage as the code pane lists it: the text load_shader_source built for a program
// variant (the one the driver compiles), with the preprocessor's conditionals resolved. Each line
// kept knows its file and line (from the loader's #line directives) and its tag (core/code_tags.h).
#pragma once
#include "render/shader_source.h"

#include <string>
#include <vector>

namespace shadelab {

struct ListingLine {
    std::string file;  // "lighting.glsl"; empty for the lines the loader wrote after #version (the defines)
    int line = 0;      // in that file, from 1
    std::string text;
    std::string tag;  // "lighting.glsl:phong" for a line ending in //@phong, else empty
};

// The lines the preprocessor keeps: #if, #ifdef, #ifndef, #elif, #else and #endif are evaluated
// with the #defines met so far and left out with the branches not taken, and so are the #line
// directives. Throws ShaderError (FILE:LINE: ...) for a condition it cannot evaluate.
std::vector<ListingLine> resolve_listing(const ShaderSource& source);

// The lines' text, each followed by a line break: what the pane shows and copies.
std::string listing_text(const std::vector<ListingLine>& lines);

}  // namespace shadelab
