// Drawing the panel never changes the lab state by itself, whichever of its groups are open: the
// state a student saves must not depend on what the panel happened to show.
#include "core/params.h"
#include "platform/headless_lab.h"
#include "ui/panel.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>

using namespace shadelab;

namespace {

// A state that gives every group something to draw, and one that the panel could be tempted to
// tidy: α' is matched to α, while the state's own α' is something else.
LabState busy_state() {
    LabState s;
    s.lighting = Lighting::BlinnPhong;
    s.exponent = 20.0f;
    s.blinn_match = true;
    s.blinn_exponent = 33.0f;
    s.space = Space::Object;
    s.scale = {1.5f, 0.5f, 1.0f};
    s.normal_transform = NormalTransform::Model;
    s.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.85f))};
    s.show.lobe_plot = s.show.heatmap = s.show.normals = true;
    s.compare.what = Compare::Lighting;  // the Compare group with both halves' widgets
    s.mistake.unnormalized_halfway = true;
    s.light_count = 3;  // the light group shows light 2, directional, and the buttons to choose another
    s.selected_light = 2;
    s.lights[1].type = LightType::Directional;
    return s;
}

}  // namespace

// Draws the panel over before with each group open alone, all closed and all open, and expects the
// state untouched each time.
static void expect_panel_leaves_state_as_it_was(const LabState& before) {
    std::string error;
    auto lab = HeadlessLab::create({900, 1400}, find_shader_directory(), error);
    ASSERT_TRUE(lab) << error;
    lab->view().ui.highlight = {"blinn_exponent", "scale", "mesh"};
    const auto draw = [&] {
        LabState state = before;
        lab->frame(state);
        EXPECT_EQ(format_state(state), format_state(before));
    };
    draw();  // the groups as they first open
    ImGuiWindow* panel = ImGui::FindWindowByName("ShadeLab");
    ASSERT_TRUE(panel) << "no panel window";

    // The groups' headers live in the panel's child windows (the pinned readout, the controls),
    // which keep their open state.
    const auto children = [&] {
        std::vector<ImGuiWindow*> list;
        for (ImGuiWindow* window : GImGui->Windows)
            if (window->ParentWindow == panel) list.push_back(window);
        return list;
    };
    ASSERT_FALSE(children().empty()) << "the panel has no child windows";
    // Draws two frames with exactly the groups for which open(title) holds; returns the contents' height.
    const auto draw_with = [&](const auto& open) {
        for (ImGuiWindow* child : children())
            for (const PanelGroup& group : panel_groups())
                child->StateStorage.SetInt(ImHashStr(group.title, 0, child->ID), open(group.title));
        draw();
        draw();
        float height = 0.0f;
        for (ImGuiWindow* child : children()) height += child->DC.CursorMaxPos.y - child->DC.CursorStartPos.y;
        return height;
    };
    const float all_closed = draw_with([](const std::string&) { return false; });
    for (const PanelGroup& panel_group : panel_groups()) {
        const std::string group = panel_group.title;
        SCOPED_TRACE("only \"" + group + "\" open");
        EXPECT_GT(draw_with([&](const std::string& title) { return title == group; }), all_closed)
            << "the group did not open: is \"" << group << "\" still a title of the panel?";
    }
    SCOPED_TRACE("all open");
    draw_with([](const std::string&) { return true; });
}

TEST(Panel, DrawingItWithAnyGroupOpenOrClosedLeavesTheStateAsItWas) {
    expect_panel_leaves_state_as_it_was(busy_state());
}

// The Compare group with the shading in three bands (its toggle, and no divider to drag).
TEST(Panel, DrawingItWithThreeShadingBandsLeavesTheStateAsItWas) {
    LabState s = busy_state();
    s.compare.what = Compare::Shading;
    s.compare.three = true;
    expect_panel_leaves_state_as_it_was(s);
}
