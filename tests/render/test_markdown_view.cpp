// draw_markdown in a real ImGui frame, headless: it wraps to the window, reserves the height it
// drew (so the next widget comes below it), and never draws past the content region, nor a list
// marker left of it.
#include "platform/headless_context.h"
#include "render/renderer.h"
#include "ui/imgui_session.h"
#include "ui/markdown_view.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

constexpr const char* kSample =
    "Blinn-Phong replaces r·v by **n·h**, with the *halfway vector* h = (l + v)/‖l + v‖ and "
    "`S = max(0, n·h)^α′`; α′ ≈ 4α gives about the same highlight as Phong.\n\n"
    "- one item\n  - a nested item that is long enough to wrap onto a second line\n\n"
    "```\nvec3 h = normalize(l + v);\n```\n";

struct Drawn {
    float height = 0.0f;  // of the markdown, in points
    Image pixels;
};

// One frame with a window of the given width at (0, 0), the markdown drawn in it.
Drawn draw_sample(float window_width, const char* markdown = kSample) {
    const glm::ivec2 size{500, 600};
    std::string error;
    auto context = HeadlessContext::create(size, error);
    EXPECT_TRUE(context) << error;
    if (!context) return {};
    ImGuiSession session(1.0f);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(size.x), float(size.y));
    io.DeltaTime = 1.0f / 60.0f;
    Drawn drawn;
    for (int frame = 0; frame < 2; ++frame) {
        session.new_frame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(window_width, float(size.y)));
        ImGui::Begin("markdown", nullptr, ImGuiWindowFlags_NoDecoration);
        const float top = ImGui::GetCursorPosY();
        draw_markdown(markdown, session.fonts());
        drawn.height = ImGui::GetCursorPosY() - top;
        ImGui::End();
        session.render();
    }
    drawn.pixels = Renderer::read_pixels(size);
    return drawn;
}

}  // namespace

TEST(MarkdownView, ANarrowerWindowWrapsIntoMoreLines) {
    const Drawn wide = draw_sample(480.0f);
    const Drawn narrow = draw_sample(240.0f);
    EXPECT_GT(wide.height, 8 * 15.0f) << "two paragraphs, two items and a code block";
    EXPECT_GT(narrow.height, 1.3f * wide.height);
}

TEST(MarkdownView, NothingIsDrawnPastTheWindow) {
    const Drawn narrow = draw_sample(240.0f);
    ASSERT_EQ(narrow.pixels.width, 500);
    int text_pixels = 0, outside = 0;
    for (int y = 0; y < narrow.pixels.height; ++y)
        for (int x = 0; x < narrow.pixels.width; ++x) {
            const unsigned char* p = &narrow.pixels.rgba[std::size_t(4 * (y * narrow.pixels.width + x))];
            const bool bright = p[0] > 150 || p[1] > 150 || p[2] > 150;
            if (bright && x < 240) ++text_pixels;
            if ((p[0] | p[1] | p[2]) != 0 && x >= 240) ++outside;
        }
    EXPECT_GT(text_pixels, 2000) << "the text was drawn";
    EXPECT_EQ(outside, 0);
}

// A two-digit marker ("12.") is wider than a list level's least indent: the level widens, so the
// markers start inside the content region (left of it, the window's padding clips them).
TEST(MarkdownView, TwoDigitListMarkersStayInsideTheContentRegion) {
    std::string list;
    for (int i = 1; i <= 12; ++i) list += std::to_string(i) + ". item\n";
    const Drawn drawn = draw_sample(480.0f, list.c_str());
    ASSERT_EQ(drawn.pixels.width, 500);
    const float padding = ImGuiStyle().WindowPadding.x;  // where the content region starts
    int leftmost = drawn.pixels.width;
    for (int y = 0; y < drawn.pixels.height; ++y)
        for (int x = 0; x < drawn.pixels.width; ++x) {
            const unsigned char* p = &drawn.pixels.rgba[std::size_t(4 * (y * drawn.pixels.width + x))];
            if (p[0] > 100 || p[1] > 100 || p[2] > 100) leftmost = std::min(leftmost, x);
        }
    EXPECT_GE(float(leftmost), padding) << "a marker begins left of the content region";
    EXPECT_LT(leftmost, 40) << "the markers were drawn";
}
