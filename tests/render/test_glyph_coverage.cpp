// Every character the lab can show has a glyph in every font: the C++ sources (their strings), the
// shaders (the code pane lists them) and the shipped lessons use only characters within the fonts'
// glyph ranges (ui/imgui_session.cpp), so none is drawn as ImGui's fallback '?'.
#include "platform/headless_context.h"
#include "ui/imgui_session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

// The code points above ASCII in a UTF-8 file, each with the first place it is at ("FILE:LINE").
void collect_code_points(const fs::path& file, std::map<char32_t, std::string>& found) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
        for (std::size_t i = 0; i < line.size();) {
            const unsigned char lead = static_cast<unsigned char>(line[i]);
            const int length = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
            char32_t c = length == 1 ? lead : lead & (0xFF >> (length + 1));
            for (int k = 1; k < length && i + std::size_t(k) < line.size(); ++k)
                c = (c << 6) | (static_cast<unsigned char>(line[i + std::size_t(k)]) & 0x3F);
            if (c >= 0x80) found.emplace(c, file.string() + ":" + std::to_string(number));
            i += std::size_t(length);
        }
}

}  // namespace

TEST(GlyphCoverage, EveryCharacterOfTheSourcesAndLessonsHasAGlyphInEveryFont) {
    std::string error;
    auto context = HeadlessContext::create({64, 64}, error);
    ASSERT_TRUE(context) << error;
    ImGuiSession session;
    ASSERT_TRUE(ImGui::GetIO().Fonts->Build());  // the glyphs are made when the atlas is built
    std::map<char32_t, std::string> found;
    const fs::path source(SHADELAB_SOURCE_DIR);
    for (const fs::path& folder : {source / "app", source / "shaders", source / "lessons"})
        for (const auto& entry : fs::recursive_directory_iterator(folder)) {
            const fs::path ext = entry.path().extension();
            if (entry.is_regular_file() && ext != ".md") collect_code_points(entry.path(), found);
        }
    ASSERT_GT(found.size(), 20u) << "Greek, maths and arrows are in the lessons";
    const UiFonts& fonts = session.fonts();
    for (ImFont* font : {fonts.text, fonts.mono, fonts.bold, fonts.heading})
        for (const auto& [c, where] : found)
            EXPECT_NE(font->FindGlyphNoFallback(ImWchar(c)), nullptr)
                << "U+" << std::hex << std::uppercase << unsigned(c) << " at " << where << " has no glyph in "
                << font->GetDebugName();
}
