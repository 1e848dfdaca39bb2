// What the code pane shows, as lines (ui/code_pane.h draws them): the program variant's two
// stages as the driver compiles them, with the preprocessor's branches resolved and the branches
// the state takes marked; the lighting equation term by term at the pick (the readout's numbers,
// core/lighting.cpp); and the C++ line that builds the normal matrix with the matrices it made.
#pragma once
#include "core/picking.h"
#include "core/spaces.h"
#include "render/renderer.h"
#include "render/shader_listing.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

enum class CodeStyle {
    Heading,   // a section's title
    Note,      // an explanation
    Code,      // a line of code that runs
    Loader,    // a line the shader loader wrote (the shared #defines)
    Taken,     // a line of a branch the state takes
    NotTaken,  // a line of a branch it does not take (the other side of a ?:)
};

struct CodeLine {
    std::string text;
    CodeStyle style = CodeStyle::Code;
    int number = 0;                   // the line in its file, for the margin (0: none)
    bool pointed = false;             // a lesson step's code.highlight names its tag
    std::optional<glm::mat3> matrix;  // drawn as a grid named text (ui/matrix_view.h)
    std::string tag;                  // a shader line's tag (core/code_tags.h), or empty
};

// A variant's two stages: load_shader_source, the text the renderer compiles, then resolve_listing.
struct StageListings {
    std::vector<ListingLine> vertex, fragment;
};
StageListings load_stage_listings(const std::filesystem::path& shader_directory, const SurfaceVariant& variant);

// state: what the picture shows (the pick's half of a compare view); frame, its lighting frame;
// readout: at the pick (hit == false: no numbers); highlight: tags a lesson step points at.
std::vector<CodeLine> code_lines(const LabState& state, const LightingFrame& frame, const Readout& readout,
                                 const SurfaceVariant& variant, const StageListings& stages,
                                 const std::vector<std::string>& highlight);

// The lines as text, each followed by a line break; a matrix is its name, then its three rows.
// What the pane's Copy button copies.
std::string code_text(const std::vector<CodeLine>& lines);

}  // namespace shadelab
