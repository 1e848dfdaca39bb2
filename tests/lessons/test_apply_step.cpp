// apply_step: a step's state is the base (the defaults) plus that step's own assignments, never
// those of earlier steps; OBJ paths resolve against the lesson's folder; the pick is applied.
#include "core/mesh_loading.h"
#include "core/params.h"
#include "lessons/lesson.h"
#include "lessons/lesson_parser.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

const fs::path kGood = fs::path(SHADELAB_TEST_DATA) / "lessons" / "good" / "blinn_phong.toml";

Lesson good_lesson() {
    LessonLoadResult result = load_lesson(kGood);
    if (!result.lesson) throw std::runtime_error(result.errors.front());
    return *result.lesson;
}

}  // namespace

TEST(ApplyStep, GivesTheDefaultsPlusTheStepsAssignments) {
    const Lesson lesson = good_lesson();
    LabState expected;
    expected.lighting = Lighting::BlinnPhong;
    expected.exponent = 32.0f;
    expected.camera.eye = {0.0f, 0.0f, 3.0f};
    expected.camera.target = {0.0f, 0.5f, 0.0f};
    expected.show.lobe_plot = true;
    expected.material.ks = 0.75f;
    expected.lights[0].attach = LightAttach::Camera;
    expected.mesh = (kGood.parent_path() / "models/tetrahedron.obj").string();
    expected.pick = Pick{true, {0.35f, 0.45f, 0.82f}};
    EXPECT_EQ(apply_step(LabState{}, lesson, 0), expected);
}

TEST(ApplyStep, StepsAreSelfContained) {
    const Lesson lesson = good_lesson();
    LabState expected;
    expected.scale = {1.0f, 0.5f, 1.0f};
    expected.normal_transform = NormalTransform::Model;
    const LabState second = apply_step(LabState{}, lesson, 1);
    EXPECT_EQ(second, expected);  // nothing of step 1 (lighting, mesh, pick) carries over
    EXPECT_EQ(apply_step(LabState{}, lesson, 2), LabState{});
    EXPECT_EQ(apply_step(LabState{}, lesson, 1), second);  // "reset this step" is the same every time
}

TEST(ApplyStep, KeepsWhatTheBaseSetsAndTheStepDoesNot) {
    const Lesson lesson = good_lesson();
    LabState base;
    base.background = {1.0f, 1.0f, 1.0f};
    base.mesh = "models/elsewhere.obj";  // not the step's: left alone
    const LabState state = apply_step(base, lesson, 2);
    EXPECT_EQ(state, base);
    EXPECT_EQ(apply_step(base, lesson, 0).background, base.background);
}

TEST(ApplyStep, TheResolvedMeshLoads) {
    const LabState state = apply_step(LabState{}, good_lesson(), 0);
    const ObjLoadResult mesh = load_state_mesh(state);
    ASSERT_TRUE(mesh.mesh) << mesh.errors.front();
    EXPECT_EQ(mesh.mesh->triangles.size(), 4u);
}

TEST(ApplyStep, RejectsStepsPastTheEndAndHandMadeBadAssignments) {
    const Lesson lesson = good_lesson();
    EXPECT_THROW(apply_step(LabState{}, lesson, 3), std::out_of_range);
    Lesson bad;
    bad.steps.push_back(Step{"S", "x", "", {}, {}, std::nullopt, {{"exponent", "0"}}, std::nullopt, {}});
    EXPECT_THROW(apply_step(LabState{}, bad, 0), std::invalid_argument);
}
