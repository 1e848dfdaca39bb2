// Lessons written from the lab: a view copied as a step loads back as the same state, with its
// pick, camera, overlays and highlight; a new lesson is a valid lesson.
#include "core/params.h"
#include "lessons/lesson.h"
#include "lessons/lesson_parser.h"
#include "lessons/step_writer.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

LabState busy_state() {
    LabState s;
    s.shading = Shading::Gouraud;
    s.lighting = Lighting::BlinnPhong;
    s.blinn_exponent = 77.25f;
    s.viewer = Viewer::Infinite;
    s.space = Space::Object;
    s.normal_transform = NormalTransform::Model;
    s.scale = {2.0f, 0.5f, 1.0f};
    s.rotate = {10.0f, -20.5f, 0.0f};
    s.mesh = "torus";
    s.tessellation = 40;
    s.light_count = 2;
    s.selected_light = 2;
    s.lights[1].type = LightType::Directional;
    s.lights[1].color = {0.25f, 0.5f, 1.0f};
    s.material.color = {0.1f, 0.9f, 0.3f};
    s.camera.eye = {1.5f, 2.0f, 2.5f};
    s.camera.fov = 30.0f;
    s.show.heatmap = s.show.normals = true;
    s.compare.what = Compare::Lighting;  // with a left value: TOML must take compare.what and compare.left.* together
    s.compare.left.exponent = 12.0f;
    s.show.gizmos = false;
    s.mistake.no_renormalize = true;
    s.pick = Pick{true, {0.125f, 0.75f, 0.5f}};
    return s;
}

Lesson parsed(const std::string& toml, const fs::path& file = "written.toml") {
    LessonLoadResult result = parse_lesson(toml, file);
    if (!result.lesson) throw std::runtime_error(result.errors.front() + "\n" + toml);
    return *result.lesson;
}

std::string one_step_lesson(const std::string& step) { return "title = \"Written\"\n\n" + step; }

}  // namespace

TEST(StepWriter, AViewCopiedAsAStepLoadsBackAsTheSameState) {
    const LabState state = busy_state();
    const std::string step = lesson_step_toml(state, {"shading", "show.heatmap"});
    const Lesson lesson = parsed(one_step_lesson(step));
    EXPECT_EQ(apply_step(LabState{}, lesson, 0), state) << step;
    EXPECT_EQ(lesson.steps[0].highlight, (std::vector<std::string>{"shading", "show.heatmap"}));
    EXPECT_EQ(lesson.steps[0].pick, state.pick.position);
}

// The shading in three bands is compare.three, a TOML boolean beside compare.what.
TEST(StepWriter, TheThreeShadingBandsLoadBack) {
    LabState state;
    state.compare.what = Compare::Shading;
    state.compare.three = true;
    const std::string step = lesson_step_toml(state, {"compare.three"});
    EXPECT_NE(step.find("compare.three = true"), std::string::npos) << step;
    EXPECT_EQ(apply_step(LabState{}, parsed(one_step_lesson(step)), 0), state) << step;
}

TEST(StepWriter, TheCodePanesHighlightLoadsBack) {
    LabState state;
    state.show.code = true;
    const std::string step = lesson_step_toml(state, {}, {"lighting.glsl:specular", "surface.frag:renormalize"});
    EXPECT_NE(step.find("code.highlight = [\"lighting.glsl:specular\", \"surface.frag:renormalize\"]\n"),
              std::string::npos)
        << step;
    const Lesson lesson = parsed(one_step_lesson(step));
    EXPECT_EQ(apply_step(LabState{}, lesson, 0), state);
    EXPECT_EQ(lesson.steps[0].code_highlight,
              (std::vector<std::string>{"lighting.glsl:specular", "surface.frag:renormalize"}));
    EXPECT_EQ(lesson_step_toml(state, {}).find("code.highlight"), std::string::npos);
}

TEST(StepWriter, OnlyWhatDiffersFromTheDefaultsIsWritten) {
    LabState state;
    state.exponent = 8.0f;
    const std::string step = lesson_step_toml(state, {});
    EXPECT_NE(step.find("\n[step.state]\nexponent = 8\n"), std::string::npos) << step;
    EXPECT_EQ(step.find("shading"), std::string::npos) << step;
    EXPECT_EQ(step.find("pick"), std::string::npos) << step;       // nothing picked
    EXPECT_EQ(step.find("highlight"), std::string::npos) << step;  // nothing highlighted
    EXPECT_EQ(lesson_step_toml(LabState{}, {}).find("[step.state]"), std::string::npos);
}

TEST(StepWriter, AnUnpickedPointStaysWhereItWas) {
    LabState state;
    state.pick = Pick{false, {0.0f, 1.0f, 0.0f}};
    const Lesson lesson = parsed(one_step_lesson(lesson_step_toml(state, {})));
    EXPECT_EQ(apply_step(LabState{}, lesson, 0), state);
}

TEST(StepWriter, AnObjInsideTheLessonsFolderIsNamedRelativeToIt) {
    TempFolder folder;
    folder.write("models/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    LabState state;
    state.mesh = (folder.path() / "models" / "tri.obj").string();
    const fs::path lesson_file = folder.path() / "lesson.toml";
    const std::string step = lesson_step_toml(state, {}, {}, lesson_file);
    EXPECT_NE(step.find("mesh = \"models/tri.obj\""), std::string::npos) << step;
    const Lesson lesson = parsed(one_step_lesson(step), lesson_file);
    EXPECT_EQ(fs::weakly_canonical(apply_step(LabState{}, lesson, 0).mesh), fs::weakly_canonical(state.mesh));
}

TEST(StepWriter, TextIsEscapedAsATomlString) {
    EXPECT_EQ(toml_string("a \"b\" \\ c\nd\x01"), "\"a \\\"b\\\" \\\\ c\\nd\\u0001\"");
}

TEST(StepWriter, ANewLessonIsAValidLessonOfTheDefaults) {
    const Lesson lesson = parsed(new_lesson_toml("Light \"and\" shade"));
    EXPECT_EQ(lesson.title, "Light \"and\" shade");
    ASSERT_EQ(lesson.steps.size(), 1u);
    EXPECT_EQ(apply_step(LabState{}, lesson, 0), LabState{});
}
