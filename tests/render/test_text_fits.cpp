// No widget text is clipped, at the sizes people use: every lesson step with the lesson pane and
// the panel (every group open) at 1024x768 and UI scale 1, and at 1920x1080 and UI scale 2 (a
// projector), in the high-contrast theme (the themes' sizes are the same; it draws the most
// borders). Text is measured against the width it has in two ways:
// - no item of a window reaches past the window's right edge (ImGui records how far its items
//   reach, CursorMaxPos, whether they are scrolled into view or not);
// - no glyph ImGui drew is cut at the side: each glyph quad of the frame's draw lists is either a
//   whole glyph of a font (its texture rectangle one of the font's) inside its clip rectangle,
//   or it was trimmed or scissored, which is how ImGui cuts text ("Reset this st"). ImGui drops
//   the glyphs past the cut, so a cut between two glyphs would leave no trace: the test widens
//   every glyph's quad (spaces included) to its whole advance, which changes no layout, so that
//   glyphs touch and any cut goes through one.
// The windows are drawn as tall as their content, so that nothing is scrolled out of sight. A
// region that scrolls sideways (the code pane's code, ui/code_pane.h) cuts nothing: what is past
// its edge is scrolled to.
#include "core/params.h"
#include "lessons/lesson_parser.h"
#include "platform/headless_context.h"
#include "platform/headless_lab.h"
#include "render/shipped_lessons.h"
#include "ui/panel.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>

#include <map>
#include <sstream>

using namespace shadelab;

namespace {

struct Setting {
    int width;
    float ui_scale;
    const char* name;
};
const Setting kSettings[] = {{1024, 1.0f, "1024_wide_UI_1"}, {1920, 2.0f, "1920_wide_UI_2"}};

// Tall enough for the panel with every group open, at these UI scales.
int tall_height(float ui_scale) { return int(4200.0f * ui_scale); }

// Every group of the panel open: the open state of a header lives in the window it is drawn in,
// keyed by its title (the readout's child window, or the controls' one).
void open_every_group() {
    for (ImGuiWindow* window : GImGui->Windows)
        if (window->ParentWindow && std::string(window->ParentWindow->Name) == "ShadeLab")
            for (const PanelGroup& group : panel_groups())
                window->StateStorage.SetInt(ImHashStr(group.title, 0, window->ID), 1);
}

// Every glyph of the session's fonts drawn over its whole advance (see the top); the layout,
// which only uses the advances, stays as it was. After the first frame: it builds the glyphs.
void make_glyphs_touch() {
    for (ImFont* font : ImGui::GetIO().Fonts->Fonts) {
        const ImFontGlyph* bar = font->FindGlyph('|');
        for (ImFontGlyph& g : font->Glyphs) {
            if (!g.Visible) {  // a space: given the bar's texture, so that it is drawn and found
                g.U0 = bar->U0, g.V0 = bar->V0, g.U1 = bar->U1, g.V1 = bar->V1;
                g.Y0 = bar->Y0, g.Y1 = bar->Y1;
                g.Visible = 1;
            }
            g.X0 = 0.0f;
            g.X1 = g.AdvanceX;
        }
    }
}

// What is cut: one line per item or glyph, "window: what".
std::vector<std::string> clipped_text() {
    std::vector<std::string> problems;
    for (ImGuiWindow* window : GImGui->Windows) {
        if (!window->Active || (window->Flags & (ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_HorizontalScrollbar)))
            continue;
        const float reach = window->DC.CursorMaxPos.x, edge = window->WorkRect.Max.x;
        if (reach > edge + 1.0f) {
            std::ostringstream line;
            line << window->Name << ": an item reaches " << reach - edge << " points past the right edge";
            problems.push_back(line.str());
        }
    }
    // Each font's glyphs by their texture rows (v0, v1): their u ranges.
    std::map<std::pair<float, float>, std::vector<std::pair<float, float>>> glyphs;
    for (const ImFont* font : ImGui::GetIO().Fonts->Fonts)
        for (const ImFontGlyph& g : font->Glyphs)
            if (g.Visible) glyphs[{g.V0, g.V1}].push_back({g.U0, g.U1});
    const ImDrawData* data = ImGui::GetDrawData();
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList* list = data->CmdLists[l];
        const ImGuiWindow* owner = ImGui::FindWindowByName(list->_OwnerName);
        if (owner && (owner->Flags & ImGuiWindowFlags_HorizontalScrollbar)) continue;
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            const ImDrawIdx* idx = list->IdxBuffer.Data + cmd.IdxOffset;
            for (unsigned i = 0; i + 6 <= cmd.ElemCount; i += 6) {
                const unsigned first = cmd.VtxOffset + idx[i];
                if (idx[i + 1] != idx[i] + 1 || idx[i + 2] != idx[i] + 2 || idx[i + 3] != idx[i] ||
                    idx[i + 4] != idx[i] + 2 || idx[i + 5] != idx[i] + 3)
                    continue;  // not a quad as ImGui writes glyphs
                const ImDrawVert& a = list->VtxBuffer[int(first)];
                const ImDrawVert& c = list->VtxBuffer[int(first) + 2];
                const auto row = glyphs.find({a.uv.y, c.uv.y});
                if (row == glyphs.end()) continue;  // not a glyph
                bool whole = false, part = false;
                for (const auto& [u0, u1] : row->second) {
                    if (a.uv.x == u0 && c.uv.x == u1) whole = true;
                    else if (a.uv.x >= u0 && c.uv.x <= u1) part = true;
                }
                const bool outside = a.pos.x < cmd.ClipRect.x - 0.5f || c.pos.x > cmd.ClipRect.z + 0.5f;
                const bool seen = c.pos.y > cmd.ClipRect.y && a.pos.y < cmd.ClipRect.w;  // not scrolled away
                if (seen && ((whole && outside) || (!whole && part))) {
                    std::ostringstream line;
                    line << list->_OwnerName << ": a glyph at (" << a.pos.x << ", " << a.pos.y << ") is cut";
                    problems.push_back(line.str());
                }
            }
        }
    }
    return problems;
}

class TextFits : public ::testing::TestWithParam<std::tuple<std::string, Setting>> {};

}  // namespace

TEST_P(TextFits, NoWidgetTextIsClippedInAnyStep) {
    const auto& [file, setting] = GetParam();
    const LessonLoadResult loaded = load_lesson(file);
    ASSERT_TRUE(loaded.lesson) << loaded.errors.front();
    std::string error;
    auto lab = HeadlessLab::create({setting.width, tall_height(setting.ui_scale)}, find_shader_directory(), error,
                                   Look{setting.ui_scale, Theme::HighContrast, false});
    ASSERT_TRUE(lab) << error;
    for (std::size_t step = 0; step < loaded.lesson->steps.size(); ++step) {
        SCOPED_TRACE(file + " step " + std::to_string(step + 1));
        LabState state;
        lab->open_lesson(*loaded.lesson, LessonOptions{std::nullopt, step, false}, state);
        if (step == 0) {  // the fonts' glyphs and the panel's windows exist after a first frame
            lab->frame(state);
            make_glyphs_touch();
        }
        open_every_group();
        lab->settled_frame(state);
        const std::vector<std::string> problems = clipped_text();
        EXPECT_TRUE(problems.empty()) << problems.size() << " cut, the first: " << problems.front();
    }
}

namespace {

// What clipped_text finds in a window 120 x 200 points holding what draw draws (its second frame).
template <class Draw>
std::vector<std::string> clipped_in_probe(const Draw& draw) {
    std::string error;
    const auto context = HeadlessContext::create({400, 300}, error);
    EXPECT_TRUE(context) << error;
    if (!context) return {};
    ImGuiSession session(1.0f);
    for (int frame = 0; frame < 2; ++frame) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(400, 300);
        io.DeltaTime = 1.0f / 60.0f;
        session.new_frame();
        make_glyphs_touch();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(120, 200));
        ImGui::Begin("probe", nullptr, ImGuiWindowFlags_NoDecoration);
        draw();
        ImGui::End();
        session.render();
    }
    return clipped_text();
}

}  // namespace

// The check must be able to fail: text cut inside a widget, and text past the window's edge.
TEST(TextFitsCheck, FindsAButtonTooNarrowForItsText) {
    EXPECT_FALSE(clipped_in_probe([] { ImGui::Button("Reset this step", ImVec2(60, 0)); }).empty());
    EXPECT_TRUE(clipped_in_probe([] { ImGui::Button("Reset", ImVec2(100, 0)); }).empty());
}

TEST(TextFitsCheck, FindsALabelPastTheWindowsEdge) {
    bool on = false;
    EXPECT_FALSE(clipped_in_probe([&] { ImGui::Checkbox("a label much too long for this window", &on); }).empty());
    EXPECT_TRUE(clipped_in_probe([&] { ImGui::Checkbox("short", &on); }).empty());
}

INSTANTIATE_TEST_SUITE_P(Lessons, TextFits,
                         ::testing::Combine(::testing::ValuesIn(test::shipped_lesson_files()),
                                            ::testing::ValuesIn(kSettings)),
                         [](const ::testing::TestParamInfo<TextFits::ParamType>& param) {
                             return test::lesson_test_name(std::get<0>(param.param)) + "_" +
                                    std::get<1>(param.param).name;
                         });
