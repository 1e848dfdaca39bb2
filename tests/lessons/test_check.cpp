// Check evaluation: tasks pass only when every requirement holds, and each requirement says its
// current value and what it needs; readout keys; multiple-choice answers.
#include "lessons/check.h"
#include "lessons/check_keys.h"

#include "core/compare.h"
#include "core/mesh.h"
#include "core/picking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace shadelab;

namespace {

const Task kBlinnTask{
    "Match the highlights",
    "Yes.",
    "Drag alpha'.",
    {{"blinn_exponent", 100.0f, 160.0f, std::nullopt}, {"lighting", std::nullopt, std::nullopt, "blinn-phong"}}};

std::vector<std::string> messages(const CheckResult& result) {
    std::vector<std::string> lines;
    for (const RequirementResult& r : result.requirements) lines.push_back(r.message());
    return lines;
}

// What a view without the compare view reads: the readout at the pick alone.
PickReadouts alone(const Readout& readout) { return {readout, 0, {}}; }

Readout hit_readout(float n_dot_l) {
    Readout readout;
    readout.hit = true;
    LightSample light;
    light.terms.n_dot_l = n_dot_l;
    light.terms.specular_factor = 0.25f;
    readout.sample.lights = {light};
    readout.faces_away_from_light = n_dot_l <= 0.0f;
    return readout;
}

}  // namespace

TEST(EvaluateTask, FailsAndSaysWhyForEachRequirement) {
    LabState state;
    state.blinn_exponent = 40.0f;
    const CheckResult result = evaluate_task(kBlinnTask, state, PickReadouts{});
    EXPECT_FALSE(result.passed);
    ASSERT_EQ(result.requirements.size(), 2u);
    EXPECT_FALSE(result.requirements[0].holds);
    EXPECT_FALSE(result.requirements[1].holds);
    EXPECT_EQ(result.requirements[0].value, "40");
    EXPECT_EQ(messages(result), (std::vector<std::string>{"blinn_exponent is 40, needs 100..160",
                                                          "lighting is phong, needs blinn-phong"}));
}

TEST(EvaluateTask, PassesOnlyWhenAllHold) {
    LabState state;
    state.lighting = Lighting::BlinnPhong;
    state.blinn_exponent = 40.0f;
    CheckResult result = evaluate_task(kBlinnTask, state, PickReadouts{});
    EXPECT_FALSE(result.passed);
    EXPECT_TRUE(result.requirements[1].holds);
    state.blinn_exponent = 160.0f;  // the bounds are inclusive
    result = evaluate_task(kBlinnTask, state, PickReadouts{});
    EXPECT_TRUE(result.passed);
    EXPECT_EQ(messages(result), (std::vector<std::string>{"blinn_exponent is 160, needs 100..160",
                                                          "lighting is blinn-phong, needs blinn-phong"}));
    state.blinn_exponent = 160.5f;
    EXPECT_FALSE(evaluate_task(kBlinnTask, state, PickReadouts{}).passed);
}

TEST(EvaluateTask, OneSidedRangesAndOtherTypes) {
    const Task task{"t",
                    "",
                    "",
                    {{"material.ks", 0.6f, std::nullopt, std::nullopt},
                     {"tessellation", std::nullopt, 32.0f, std::nullopt},
                     {"show.lobe_plot", std::nullopt, std::nullopt, "on"},
                     {"scale", std::nullopt, std::nullopt, "1,0.5,1"},
                     {"mesh", std::nullopt, std::nullopt, "teapot"}}};
    LabState state;
    EXPECT_EQ(messages(evaluate_task(task, state, PickReadouts{})),
              (std::vector<std::string>{"material.ks is 0.5, needs at least 0.6",
                                        "tessellation is 64, needs at most 32", "show.lobe_plot is off, needs on",
                                        "scale is 1,1,1, needs 1,0.5,1", "mesh is sphere, needs teapot"}));
    state.material.ks = 0.6f;  // 0.6 as a float, compared as a float
    state.tessellation = 32;
    state.show.lobe_plot = true;
    state.scale = {1.0f, 0.5f, 1.0f};
    state.mesh = "teapot";
    EXPECT_TRUE(evaluate_task(task, state, PickReadouts{}).passed);
}

TEST(EvaluateTask, ReadoutValuesAreUndefinedWithNothingPicked) {
    const Task task{"t",
                    "",
                    "",
                    {{"readout.hit", std::nullopt, std::nullopt, "on"},
                     {"readout.n_dot_l", 0.5f, std::nullopt, std::nullopt},
                     {"readout.faces_away_from_light", std::nullopt, std::nullopt, "off"}}};
    const CheckResult nothing = evaluate_task(task, LabState{}, PickReadouts{});
    EXPECT_FALSE(nothing.passed);
    EXPECT_EQ(messages(nothing),
              (std::vector<std::string>{"readout.hit is off, needs on",
                                        "readout.n_dot_l is undefined (nothing picked), needs at least 0.5",
                                        "readout.faces_away_from_light is undefined (nothing picked), needs off"}));

    EXPECT_TRUE(evaluate_task(task, LabState{}, alone(hit_readout(0.75f))).passed);
    EXPECT_EQ(messages(evaluate_task(task, LabState{}, alone(hit_readout(-0.25f)))),
              (std::vector<std::string>{"readout.hit is on, needs on", "readout.n_dot_l is -0.25, needs at least 0.5",
                                        "readout.faces_away_from_light is on, needs off"}));
}

TEST(EvaluateTask, WorksOnARealReadout) {
    LabState state;  // sphere seen from +z, light up and to the right
    const Mesh mesh = make_builtin_mesh(state.mesh, state.tessellation);
    const glm::ivec2 size{64, 64};
    const Readout readout = make_readout(state, mesh, size, size / 2);
    ASSERT_TRUE(readout.hit);
    const Task task{
        "t",
        "",
        "",
        {{"readout.n_dot_l", 0.0f, 1.0f, std::nullopt}, {"readout.specular_factor", 0.0f, 1.0f, std::nullopt}}};
    const CheckResult result = evaluate_task(task, state, alone(readout));
    EXPECT_TRUE(result.passed);
    // Shown as the panel prints numbers: three decimals at most, trailing zeros dropped.
    const std::string n_dot_l = result.requirements[0].value;
    EXPECT_LE(n_dot_l.size() - n_dot_l.find('.'), 4u) << n_dot_l;
    EXPECT_NEAR(std::stof(n_dot_l), readout.selected_light().terms.n_dot_l, 0.0005f);
    EXPECT_LT(readout.selected_light().terms.specular_factor, 0.0005f);  // far from the highlight: 1e-9 reads "0"
    EXPECT_EQ(result.requirements[1].value, "0");
}

TEST(EvaluateTask, UnknownKeysInAHandMadeTaskThrow) {
    const Task task{"t", "", "", {{"no.such.key", 1.0f, std::nullopt, std::nullopt}}};
    EXPECT_THROW(evaluate_task(task, LabState{}, PickReadouts{}), std::invalid_argument);
}

// lessons/FORMAT.md is where a lesson's author finds the keys: every one is named there.
TEST(CheckKeys, EveryReadoutKeyIsInTheFormatsTable) {
    std::ifstream file(std::string(SHADELAB_SOURCE_DIR) + "/lessons/FORMAT.md");
    const std::string format((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(format.empty());
    for (const ReadoutKey& k : readout_keys()) {
        EXPECT_TRUE(CheckKey::find(k.name)) << k.name;
        EXPECT_NE(format.find("`" + k.name + "`"), std::string::npos) << k.name << " is not in lessons/FORMAT.md";
    }
    for (const Param& p : params()) EXPECT_TRUE(CheckKey::find(p.name)) << p.name;
    EXPECT_FALSE(CheckKey::find("readout.colour"));
}

// The readout keys read the lab's own readout: at the centre of the default sphere, n = v =
// (0, 0, 1) in eye space, and the default light (2, 2.5, 2) lies at L_e = (2, 2.5, −1), 1 in front
// of the eye plane (w = 1), so l = (2, 2.5, 1)/√11.25.
TEST(CheckKeys, ReadoutKeysReadTheReadout) {
    LabState state;
    state.pick = Pick{true, {0.0f, 0.0f, 1.0f}};
    const Mesh mesh = make_sphere(64);
    const Readout readout = readout_at_pick(state, mesh, {800, 600});
    const auto number = [&](const char* key) { return CheckKey::find(key)->current_number(state, alone(readout)); };
    const float root = std::sqrt(11.25f);
    EXPECT_NEAR(*number("readout.n_z"), 1.0f, 1e-4f);
    EXPECT_NEAR(*number("readout.l_x"), 2.0f / root, 1e-4f);
    EXPECT_NEAR(*number("readout.angle_n_l"), glm::degrees(std::acos(1.0f / root)), 0.01f);
    EXPECT_NEAR(*number("readout.angle_l_v"), glm::degrees(std::acos(1.0f / root)), 0.01f);
    EXPECT_NEAR(*number("readout.l_plus_v_length"),
                glm::length(glm::vec3(2.0f, 2.5f, 1.0f) / root + glm::vec3(0, 0, 1)), 1e-4f);
    EXPECT_NEAR(*number("readout.light_y"), 2.5f, 1e-4f);
    EXPECT_NEAR(*number("readout.light_z"), -1.0f, 1e-4f);
    EXPECT_NEAR(*number("readout.light_clip_w"), 1.0f, 1e-4f);
    EXPECT_NEAR(*number("readout.eye_z"), 0.0f, 1e-6f);
    EXPECT_NEAR(*number("readout.p_x"), 0.0f, 1e-4f);  // the front of the unit sphere, 2 in front of the eye
    EXPECT_NEAR(*number("readout.p_z"), -2.0f, 1e-4f);
    EXPECT_NEAR(*number("readout.normal_error"), 0.0f, 0.01f);
    EXPECT_NEAR(*number("readout.diffuse_r"), 0.7f * 0.85f / root, 1e-4f);
    EXPECT_FALSE(number("readout.pixel_r")) << "no frame drew it";
    EXPECT_EQ(CheckKey::find("readout.pixel_r")->undefined_reason(state, alone(readout)),
              "no GPU pixel: nothing was drawn with GL, or the pick is outside the view");
    EXPECT_TRUE(CheckKey::find("readout.pixel_g")->needs_gpu());
    EXPECT_FALSE(CheckKey::find("readout.color_g")->needs_gpu());

    state.space = Space::Clip;
    const Readout clip = readout_at_pick(state, mesh, {800, 600});
    EXPECT_FALSE(CheckKey::find("readout.eye_x")->current_number(state, alone(clip)));
    EXPECT_EQ(CheckKey::find("readout.eye_x")->undefined_reason(state, alone(clip)),
              "the eye is at infinity in clip space");
    EXPECT_NEAR(*CheckKey::find("readout.light_clip_w")->current_number(state, alone(clip)), 1.0f, 1e-4f);
    EXPECT_EQ(CheckKey::find("readout.n_x")->undefined_reason(LabState{}, {}), "nothing picked");
}

// The cost table's totals need no pick. Eye space with one world light: p_e = VM p_m,
// gl_Position = P p_e and n_e per vertex, L_e = V L_w per frame; object space: PVM p_m per vertex,
// L_m = M⁻¹ L_w and e_m per frame.
TEST(CheckKeys, CostTotalsNeedNoPick) {
    LabState state;
    const Readout nothing;
    const auto number = [&](const char* key) { return CheckKey::find(key)->current_number(state, alone(nothing)); };
    EXPECT_EQ(number("readout.products_per_vertex"), 3.0f);
    EXPECT_EQ(number("readout.products_per_frame"), 1.0f);
    state.space = Space::Object;
    EXPECT_EQ(number("readout.products_per_vertex"), 1.0f);
    EXPECT_EQ(number("readout.products_per_frame"), 2.0f);
    EXPECT_EQ(CheckKey::find("readout.products_per_frame")->current_text(state, alone(nothing)), "2");
    EXPECT_TRUE(CheckKey::find("readout.products_per_frame")->is_number());
}

// readout.left.KEY and readout.right.KEY are each readout key read on that half: the value the key
// itself has in half_state at the same pick, whichever half the pick is in. Comparing the space
// makes every kind of key differ somewhere (the points, the vectors, the cost totals).
TEST(CheckKeys, EachHalfsKeysReadThatHalfsReadout) {
    LabState state;
    state.compare.what = Compare::Space;
    state.compare.left.space = Space::Object;
    state.scale = {1.5f, 1.0f, 1.0f};
    state.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.8f))};
    const Mesh mesh = make_sphere(64);
    const Readout left = readout_at_pick(half_state(state, Half::Left), mesh, {800, 600});
    const Readout right = readout_at_pick(half_state(state, Half::Right), mesh, {800, 600});
    std::size_t differing = 0;
    for (const PickReadouts& readouts : {PickReadouts{left, 0, {left, right}}, PickReadouts{right, 1, {left, right}}})
        for (const ReadoutKey& k : readout_keys()) {
            const auto own = [&](Half half, const Readout& readout) {
                return CheckKey::find(k.name)->current_text(half_state(state, half), alone(readout));
            };
            const auto left_key = CheckKey::find("readout.left." + k.name.substr(8));
            const auto right_key = CheckKey::find("readout.right." + k.name.substr(8));
            ASSERT_TRUE(left_key && right_key) << k.name;
            EXPECT_EQ(left_key->name(), "readout.left." + k.name.substr(8));
            EXPECT_EQ(left_key->current_text(state, readouts), own(Half::Left, left)) << k.name;
            EXPECT_EQ(right_key->current_text(state, readouts), own(Half::Right, right)) << k.name;
            EXPECT_EQ(left_key->is_number(), CheckKey::find(k.name)->is_number());
            differing += own(Half::Left, left) != own(Half::Right, right) ? 1 : 0;
        }
    EXPECT_GT(differing, 20u);
    EXPECT_EQ(CheckKey::find("readout.left.products_per_vertex")->current_text(state, {right, 1, {left, right}}), "1");
    EXPECT_EQ(CheckKey::find("readout.right.products_per_vertex")->current_text(state, {right, 1, {left, right}}), "3");
}

TEST(CheckKeys, AHalfsKeysAreUndefinedWithoutTheCompareView) {
    LabState state;
    state.pick = Pick{true, {0.0f, 0.0f, 1.0f}};
    const Readout readout = readout_at_pick(state, make_sphere(32), {800, 600});
    const auto key = CheckKey::find("readout.right.n_dot_l");
    EXPECT_TRUE(CheckKey::find("readout.n_dot_l")->current_number(state, alone(readout)));
    EXPECT_FALSE(key->current_number(state, {readout, 1, {readout, readout}}));
    EXPECT_EQ(key->undefined_reason(state, alone(readout)), "the compare view is off, so there is no right half");
    EXPECT_EQ(messages(evaluate_task(Task{"", "", "", {{"readout.left.hit", std::nullopt, std::nullopt, "on"}}}, state,
                                     alone(readout))),
              std::vector<std::string>{
                  "readout.left.hit is undefined (the compare view is off, so there is no left half), needs on"});
    EXPECT_FALSE(CheckKey::find("readout.middle.n_dot_l"));
    EXPECT_FALSE(CheckKey::find("readout.left.left.n_dot_l"));
    EXPECT_FALSE(CheckKey::find("readout.left.scale"));
}

// Only the half the pick is in was drawn at the pick, so only its GPU pixel can be read.
TEST(CheckKeys, OnlyThePicksHalfHasAGpuPixel) {
    LabState state;
    state.compare.what = Compare::Shading;
    state.pick = Pick{true, {0.0f, 0.0f, 1.0f}};
    Readout drawn;
    drawn.hit = true;
    drawn.gpu_pixel = glm::vec3(0.5f);
    Readout other;
    other.hit = true;
    const PickReadouts readouts{drawn, 0, {drawn, other}};
    EXPECT_EQ(CheckKey::find("readout.left.pixel_r")->current_text(state, readouts), "0.5");
    EXPECT_TRUE(CheckKey::find("readout.right.pixel_r")->needs_gpu());
    EXPECT_FALSE(CheckKey::find("readout.right.pixel_r")->current_text(state, readouts));
    EXPECT_EQ(CheckKey::find("readout.right.pixel_r")->undefined_reason(state, readouts),
              "the pick is in the other half, so no GPU pixel was drawn there in this one");
}

// The shading in three bands: readout.flat.KEY, readout.gouraud.KEY and readout.phong.KEY read each
// band's readout (the first, the middle and the last), whichever band the pick is in; the halves'
// keys read the first and the last band. Without three bands, the band keys are undefined.
TEST(CheckKeys, EachShadingBandsKeysReadThatBandsReadout) {
    LabState state;
    state.compare.what = Compare::Shading;
    state.compare.three = true;
    state.pick = Pick{true, glm::normalize(glm::vec3(0.3f, 0.4f, 0.8f))};
    const Mesh mesh = make_sphere(16);
    const std::vector<Readout> bands = band_readouts_at_pick(state, mesh, {800, 600});
    ASSERT_EQ(bands.size(), 3u);
    const char* const words[] = {"flat", "gouraud", "phong"};
    for (int picked = 0; picked < 3; ++picked) {
        const PickReadouts readouts{bands[std::size_t(picked)], picked, bands};
        for (int band = 0; band < 3; ++band) {
            const auto own = CheckKey::find("readout.specular_factor")
                                 ->current_text(band_state(state, band), alone(bands[std::size_t(band)]));
            const auto key = CheckKey::find("readout." + std::string(words[band]) + ".specular_factor");
            ASSERT_TRUE(key);
            EXPECT_EQ(key->current_text(state, readouts), own) << words[band];
        }
        EXPECT_EQ(CheckKey::find("readout.left.specular_factor")->current_text(state, readouts),
                  CheckKey::find("readout.flat.specular_factor")->current_text(state, readouts));
        EXPECT_EQ(CheckKey::find("readout.right.specular_factor")->current_text(state, readouts),
                  CheckKey::find("readout.phong.specular_factor")->current_text(state, readouts));
    }
    EXPECT_NE(CheckKey::find("readout.flat.specular_factor")->current_text(state, {bands[1], 1, bands}),
              CheckKey::find("readout.gouraud.specular_factor")->current_text(state, {bands[1], 1, bands}))
        << "the bands do not differ at the pick: the test could not tell them apart";
    EXPECT_EQ(CheckKey::find("readout.gouraud.pixel_r")->undefined_reason(state, {bands[0], 0, bands}),
              "the pick is in another band, so no GPU pixel was drawn there in this one");
    state.compare.three = false;
    EXPECT_FALSE(CheckKey::find("readout.gouraud.n_dot_l")->current_text(state, {bands[0], 0, {bands[0], bands[2]}}));
    EXPECT_EQ(CheckKey::find("readout.gouraud.n_dot_l")->undefined_reason(state, {bands[0], 0, {bands[0], bands[2]}}),
              "the compare view does not show the shading in three bands (compare.three), so there is no gouraud "
              "band");
}

TEST(CheckKeys, TextFormsFollowTheParameter) {
    EXPECT_EQ(CheckKey::find("show.heatmap")->text_form("true"), "on");
    EXPECT_EQ(CheckKey::find("readout.hit")->text_form("no"), "off");
    EXPECT_EQ(CheckKey::find("scale")->text_form("1, 2, 3"), "1,2,3");
    EXPECT_EQ(CheckKey::find("lighting")->text_form("blinn"), std::nullopt);
    EXPECT_TRUE(CheckKey::find("exponent")->is_number());
    EXPECT_FALSE(CheckKey::find("exponent")->allows_equals());
    EXPECT_TRUE(CheckKey::find("tessellation")->allows_equals());
    EXPECT_FALSE(CheckKey::find("readout.n_dot_h")->allows_equals());
}

TEST(EvaluateQuestion, SaysWhetherCorrectWithTheExplanation) {
    const Question question{"Which matrix transforms normals correctly?",
                            {{"M", false, "M tilts normals under a nonuniform scale."},
                             {"M^-T", true, "It keeps normals perpendicular to transformed tangents."}}};
    const QuestionResult wrong = evaluate_question(question, 0);
    EXPECT_FALSE(wrong.correct);
    EXPECT_EQ(wrong.explanation, "M tilts normals under a nonuniform scale.");
    const QuestionResult right = evaluate_question(question, 1);
    EXPECT_TRUE(right.correct);
    EXPECT_EQ(right.explanation, "It keeps normals perpendicular to transformed tangents.");
    EXPECT_THROW(evaluate_question(question, 2), std::out_of_range);
}
