// The code pane shows the code that runs: a stage's listing is the text the loader builds for the
// renderer's program variant with the preprocessor resolved (a define changes which lines show,
// and the listing itself compiles), its branch lines are marked by the state, the tags agree with
// the shaders' //@ markers, and its Copy button copies exactly what it shows.
#include "core/code_tags.h"
#include "core/read_file.h"
#include "platform/headless_lab.h"
#include "render/shader_listing.h"
#include "ui/code_view.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

bool shows(const std::vector<ListingLine>& lines, const std::string& text) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const ListingLine& l) { return l.text.find(text) != std::string::npos; });
}

StageListings stages_of(const SurfaceVariant& variant) { return load_stage_listings(find_shader_directory(), variant); }

// The style of the code pane's lines that carry a tag's marker.
std::set<CodeStyle> styles_of(const std::vector<CodeLine>& lines, const std::string& tag) {
    const std::string marker = std::string(kCodeTagMarker) + tag.substr(tag.find(':') + 1);
    std::set<CodeStyle> styles;
    for (const CodeLine& l : lines)
        if (l.text.size() >= marker.size() && l.text.find(marker) != std::string::npos) styles.insert(l.style);
    return styles;
}

std::vector<CodeLine> pane_lines(const LabState& state, const std::vector<std::string>& highlight = {}) {
    const LightingFrame frame = make_lighting_frame(state, 1.5f);
    const SurfaceVariant variant = surface_variant(state, frame, state.show.heatmap, normal_mapping(state, true));
    return code_lines(state, frame, Readout{}, variant, stages_of(variant), highlight);
}

}  // namespace

TEST(CodeListing, ADefineChangesWhichLinesShow) {
    const StageListings flat = stages_of({Shading::Flat, false, 1}), phong = stages_of({Shading::Phong, false, 1});
    EXPECT_TRUE(shows(flat.vertex, "flat out vec3 v_color;"));
    EXPECT_FALSE(shows(flat.vertex, "out vec3 v_normal;"));
    EXPECT_TRUE(shows(phong.vertex, "out vec3 v_normal;"));
    EXPECT_FALSE(shows(phong.vertex, "v_color"));
    EXPECT_TRUE(shows(phong.fragment, "lighting(n, v_position"));
    EXPECT_FALSE(shows(phong.fragment, "heat_color"));
    const StageListings heatmap = stages_of({Shading::Phong, true, 1});
    EXPECT_TRUE(shows(heatmap.fragment, "heat_color"));
    EXPECT_FALSE(shows(heatmap.fragment, "lighting(n, v_position"));
    for (const StageListings* stages : {&flat, &phong, &heatmap})
        for (const auto* stage : {&stages->vertex, &stages->fragment}) {
            EXPECT_FALSE(shows(*stage, "#if")) << "a conditional left in the listing";
            EXPECT_FALSE(shows(*stage, "#include")) << "lighting.glsl is spliced in, as the loader does";
            EXPECT_TRUE(shows(*stage, "vec3 light_share("));
        }
    EXPECT_TRUE(shows(stages_of({Shading::Phong, false, 3}).fragment, "#define LIGHTS 3"));
}

TEST(CodeListing, EachLineKnowsItsFileAndLine) {
    const StageListings phong = stages_of({Shading::Phong, false, 1});
    int checked = 0;
    for (const ListingLine& line : phong.fragment) {
        if (line.file.empty()) {
            EXPECT_EQ(line.text.rfind("#define ", 0), 0u) << "only the loader's defines have no file: " << line.text;
            continue;
        }
        std::string error;
        const auto text = read_input_file(find_shader_directory() / line.file, kShaderFile, error);
        ASSERT_TRUE(text) << error;
        std::istringstream lines(*text);
        std::string expected;
        for (int i = 0; i < line.line; ++i) std::getline(lines, expected);
        EXPECT_EQ(line.text, expected) << line.file << ":" << line.line;
        ++checked;
    }
    EXPECT_GT(checked, 60);
}

TEST(CodeListing, TheListingIsWhatCompilesForEveryVariant) {
    std::string error;
    auto context = HeadlessContext::create({8, 8}, error);
    ASSERT_TRUE(context) << error;
    for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (const bool heatmap : {false, true})
            for (const int lights : {1, kMaxLights}) {
                const StageListings stages = stages_of({shading, heatmap, lights});
                for (const auto& [stage, type] :
                     {std::pair{&stages.vertex, GL_VERTEX_SHADER}, std::pair{&stages.fragment, GL_FRAGMENT_SHADER}}) {
                    const std::string text = listing_text(*stage);
                    const char* source = text.c_str();
                    const GLuint shader = glCreateShader(type);
                    glShaderSource(shader, 1, &source, nullptr);
                    glCompileShader(shader);
                    GLint ok = 0;
                    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
                    char log[1024] = "";
                    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
                    glDeleteShader(shader);
                    EXPECT_TRUE(ok) << "SHADING " << int(shading) << " HEATMAP " << heatmap << ": " << log;
                }
            }
}

TEST(CodeListing, AConditionItCannotEvaluateIsAnError) {
    ShaderSource source{"#version 330 core\n#if SHADING == SHADING_TOON\nfoo\n#endif\n", {"x.frag"}};
    try {
        resolve_listing(source);
        FAIL() << "no error";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("x.frag:2: cannot evaluate #if"), std::string::npos) << e.what();
    }
    EXPECT_THROW(resolve_listing({"#version 330 core\n#ifdef A\n", {"x.frag"}}), ShaderError);
    const auto kept = resolve_listing({"#version 330 core\n#define A 2\n#if A > 1 && !defined(B)\nyes\n#elif A\nno\n"
                                       "#else\nno\n#endif\n",
                                       {"x.frag"}});
    EXPECT_EQ(listing_text(kept), "#version 330 core\n#define A 2\nyes\n");
}

TEST(CodeListing, TheTagTableAndTheShadersMarkersAgree) {
    // Every "//@NAME" at the end of a line of the shader files, read here on their own.
    std::set<std::string> marked;
    for (const char* file : {"lighting.glsl", "surface.vert", "surface.frag"}) {
        std::string error;
        const auto text = read_input_file(find_shader_directory() / file, kShaderFile, error);
        ASSERT_TRUE(text) << error;
        std::istringstream lines(*text);
        for (std::string line; std::getline(lines, line);) {
            const std::size_t at = line.rfind(kCodeTagMarker);
            if (at == std::string::npos) continue;
            const std::string name = line.substr(at + kCodeTagMarker.size());
            if (!name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos)
                marked.insert(std::string(file) + ":" + name);
        }
    }
    const std::vector<std::string> names = code_tag_names();
    EXPECT_EQ(marked, std::set<std::string>(names.begin(), names.end()));
}

TEST(CodeListing, TheBranchesTheStateTakesAreMarked) {
    LabState s;  // Phong lighting, local viewer, eye space
    std::vector<CodeLine> lines = pane_lines(s);
    EXPECT_EQ(styles_of(lines, "lighting.glsl:phong"), std::set{CodeStyle::Taken});
    EXPECT_EQ(styles_of(lines, "lighting.glsl:blinn_phong"), std::set{CodeStyle::NotTaken});
    EXPECT_EQ(styles_of(lines, "lighting.glsl:local_viewer"), std::set{CodeStyle::Taken});
    EXPECT_EQ(styles_of(lines, "surface.frag:renormalize"), std::set{CodeStyle::Taken});
    EXPECT_EQ(styles_of(lines, "lighting.glsl:specular"), std::set{CodeStyle::Code});

    s.lighting = Lighting::BlinnPhong;
    s.viewer = Viewer::Infinite;
    s.mistake.no_renormalize = true;
    lines = pane_lines(s);
    EXPECT_EQ(styles_of(lines, "lighting.glsl:phong"), std::set{CodeStyle::NotTaken});
    EXPECT_EQ(styles_of(lines, "lighting.glsl:blinn_phong"), std::set{CodeStyle::Taken});
    EXPECT_EQ(styles_of(lines, "lighting.glsl:infinite_viewer"), std::set{CodeStyle::Taken});
    EXPECT_EQ(styles_of(lines, "surface.frag:no_renormalize"), std::set{CodeStyle::Taken});

    s = LabState{};
    s.space = Space::Clip;  // the eye is at infinity: the infinite viewer's v, whatever the viewer says
    lines = pane_lines(s);
    EXPECT_EQ(styles_of(lines, "lighting.glsl:divide_by_w"), std::set{CodeStyle::Taken});
    EXPECT_EQ(styles_of(lines, "lighting.glsl:infinite_viewer"), std::set{CodeStyle::Taken});

    s = LabState{};
    s.shading = Shading::Gouraud;  // no per-pixel normal: the renormalising lines are not in the program
    EXPECT_TRUE(styles_of(pane_lines(s), "surface.frag:renormalize").empty());
}

TEST(CodeListing, ALessonsHighlightFramesItsLines) {
    const std::vector<CodeLine> lines = pane_lines(LabState{}, {"lighting.glsl:specular"});
    for (const CodeLine& l : lines) EXPECT_EQ(l.pointed, l.text.find("//@specular") != std::string::npos) << l.text;
}

TEST(CodePane, CopyCopiesWhatThePaneShows) {
    std::string error;
    auto lab = HeadlessLab::create({1280, 720}, find_shader_directory(), error);
    ASSERT_TRUE(lab) << error;
    LabState state;
    state.show.code = true;
    state.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.85f))};
    lab->settled_frame(state);
    ImGui::SetClipboardText("");
    lab->view().ui.code.copy_requested = true;
    lab->frame(state);
    const std::string shown = lab->view().ui.code.shown;
    EXPECT_NE(shown.find("glm::mat3 N = glm::transpose(glm::inverse(glm::mat3(V * M)));"), std::string::npos);
    EXPECT_NE(shown.find("specular [n.l > 0] ks S L"), std::string::npos);
    EXPECT_NE(shown.find("vec3 light_share("), std::string::npos);
    EXPECT_EQ(std::string(ImGui::GetClipboardText()), shown);
    EXPECT_FALSE(lab->view().ui.code.copy_requested);
}
