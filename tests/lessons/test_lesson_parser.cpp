// The lesson parser: a good lesson with every field, and each malformed lesson under
// tests/data/lessons/bad/ with its exact errors (file, line, column and message).
#include "lessons/lesson_parser.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <map>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

const fs::path kLessons = fs::path(SHADELAB_TEST_DATA) / "lessons";

// The errors of bad/NAME, each "LINE:COLUMN: message" (the file name is prepended here).
const std::map<std::string, std::vector<std::string>> kBadLessons{
    {"syntax_error.toml",
     {"5:21: TOML syntax error: Error while parsing string: unescaped control characters other than TAB (U+0009) "
      "are explicitly prohibited"}},
    {"unknown_top_field.toml",
     {"1:1: unknown field 'titel' at the top of the lesson (did you mean 'title'? accepted: title, summary, step)",
      "1:1: missing field 'title' at the top of the lesson (expected a string)"}},
    {"unknown_step_field.toml",
     {"7:1: missing field 'text' in step 2 (expected a string)",
      "9:1: unknown field 'txt' in step 2 (did you mean 'text'? accepted: title, text, teacher_notes, highlight, "
      "code, pick, state, check, claim)"}},
    {"missing_step_text.toml", {"3:1: missing field 'text' in step 1 (expected a string)"}},
    {"wrong_type.toml", {"1:9: field 'title' at the top of the lesson must be a string (got an integer)"}},
    {"no_steps.toml", {"1:1: the lesson has no steps (expected at least one [[step]] table with a title and text)"}},
    {"unknown_state_key.toml",
     {"7:1: step 1 state: unknown key 'camra.eye' (did you mean 'camera.eye'? see `shadelab params` for the "
      "accepted keys)"}},
    {"renamed_light_keys.toml",
     {"6:14: step 1 highlight: unknown parameter 'light.attach' (the lights are numbered since there can be 4: it is "
      "light1.attach now, and light2 .. light4 are the others; see `shadelab params` for the accepted names)",
      "8:1: step 1 state: unknown key 'light.position' (the lights are numbered since there can be 4: it is "
      "light1.position now, and light2 .. light4 are the others; see `shadelab params` for the accepted keys)",
      "14:7: requirement 1 of step 1: unknown key 'light.attach' (the lights are numbered since there can be 4: it is "
      "light1.attach now, and light2 .. light4 are the others; accepted: a parameter name (see `shadelab params`) "
      "or a readout key (lessons/FORMAT.md): readout.hit, readout.n_dot_l, readout.angle_r_v, readout.n_x, "
      "readout.light_clip_w, readout.pixel_r, ..., and in the compare view each half's: readout.left.n_dot_l, "
      "readout.right.n_dot_l, ..., and with the three shading bands each band's: "
      "readout.flat.n_dot_l, readout.gouraud.n_dot_l, readout.phong.n_dot_l, ...)"}},
    {"bad_state_value.toml", {"7:12: step 1 state: exponent: '0' is not accepted: expected a number in [1, 2048]"}},
    {"state_set_twice.toml", {"8:1: step 1 state: 'camera.eye' is set twice (first on line 7)"}},
    {"bad_state_combination.toml", {"6:1: step 1 state: camera.near (5) must be less than camera.far (2)"}},
    {"three_bands_not_shading.toml",
     {"6:1: step 1 state: compare.three=on needs compare.what=shading (it is exponent): only the shading is "
      "compared in three bands"}},
    {"unknown_highlight.toml",
     {"6:26: step 1 highlight: unknown parameter 'blin_exponent' (did you mean 'blinn_exponent'? see `shadelab "
      "params` for the accepted names)"}},
    {"unknown_code_tag.toml",
     {"6:45: step 1 code.highlight: unknown code tag 'lighting.glsl:blin_phong' (did you mean "
      "'lighting.glsl:blinn_phong'? accepted: lighting.glsl:no_divide_by_w, lighting.glsl:divide_by_w, "
      "lighting.glsl:local_viewer, lighting.glsl:infinite_viewer, lighting.glsl:reflection, lighting.glsl:halfway, "
      "lighting.glsl:halfway_mistake, lighting.glsl:phong, lighting.glsl:blinn_phong, lighting.glsl:ambient, "
      "lighting.glsl:diffuse, lighting.glsl:specular, surface.vert:normal_matrix, surface.frag:renormalize, "
      "surface.frag:no_renormalize)"}},
    {"bad_pick.toml",
     {"6:8: field 'pick' in step 1 must be 3 finite numbers [x, y, z] in object coordinates (got 2 values)"}},
    {"pick_not_finite.toml",
     {"6:8: field 'pick' in step 1 must be 3 finite numbers [x, y, z] in object coordinates (value 2 is nan)"}},
    {"missing_obj.toml",
     {"7:8: step 1 state: mesh 'models/missing.obj' does not exist (OBJ paths are relative to the lesson's folder)"}},
    {"obj_escapes.toml",
     {"7:8: step 1 state: mesh '../../obj/cube.obj' leaves the lesson's folder (OBJ paths must stay inside the "
      "folder of the lesson file)"}},
    {"obj_absolute.toml",
     {"7:8: step 1 state: mesh '/etc/cube.obj' is an absolute path (OBJ paths are relative to the lesson's folder)"}},
    {"unknown_check_type.toml", {"7:8: unknown check type 'quiz' in the check of step 1 (accepted: task, choice)"}},
    {"unknown_check_field.toml",
     {"9:1: unknown field 'hnit' in the check of step 1 (did you mean 'hint'? accepted: type, task, success, hint, "
      "require)"}},
    {"task_without_requirements.toml",
     {"6:1: missing field 'require' in the check of step 1 (expected at least one [[step.check.require]] table)"}},
    {"unknown_requirement_key.toml",
     {"10:7: requirement 1 of step 1: unknown key 'blin_exponent' (did you mean 'blinn_exponent'? accepted: a "
      "parameter name (see `shadelab params`) or a readout key (lessons/FORMAT.md): readout.hit, readout.n_dot_l, "
      "readout.angle_r_v, readout.n_x, readout.light_clip_w, readout.pixel_r, ..., and in the compare view each "
      "half's: readout.left.n_dot_l, readout.right.n_dot_l, ..., and with the three shading bands each band's: "
      "readout.flat.n_dot_l, readout.gouraud.n_dot_l, readout.phong.n_dot_l, ...)"}},
    {"claim_unknown_key.toml",
     {"9:7: claim 1 of step 1: unknown key 'readout.n_dot_k' (did you mean 'readout.n_dot_l'? accepted: a "
      "parameter name (see `shadelab params`) or a readout key (lessons/FORMAT.md): readout.hit, readout.n_dot_l, "
      "readout.angle_r_v, readout.n_x, readout.light_clip_w, readout.pixel_r, ..., and in the compare view each "
      "half's: readout.left.n_dot_l, readout.right.n_dot_l, ..., and with the three shading bands each band's: "
      "readout.flat.n_dot_l, readout.gouraud.n_dot_l, readout.phong.n_dot_l, ...)"}},
    {"claim_unknown_half.toml",
     {"9:7: claim 1 of step 1: unknown key 'readout.middle.n_dot_l' (there is no half or band 'middle': "
      "readout.left.n_dot_l, readout.right.n_dot_l, readout.flat.n_dot_l, readout.gouraud.n_dot_l or "
      "readout.phong.n_dot_l? accepted: a parameter name (see `shadelab params`) or a "
      "readout key (lessons/FORMAT.md): readout.hit, "
      "readout.n_dot_l, readout.angle_r_v, readout.n_x, readout.light_clip_w, readout.pixel_r, ..., and in the "
      "compare view each half's: readout.left.n_dot_l, readout.right.n_dot_l, ..., and with the three shading bands "
      "each band's: "
      "readout.flat.n_dot_l, readout.gouraud.n_dot_l, readout.phong.n_dot_l, ...)",
      "14:7: claim 2 of step 1: unknown key 'readout.lefy.n_dot_l' (did you mean 'readout.left.n_dot_l'? accepted: a "
      "parameter name (see `shadelab params`) or a readout key (lessons/FORMAT.md): readout.hit, "
      "readout.n_dot_l, readout.angle_r_v, readout.n_x, readout.light_clip_w, readout.pixel_r, ..., and in the "
      "compare view each half's: readout.left.n_dot_l, readout.right.n_dot_l, ..., and with the three shading bands "
      "each band's: "
      "readout.flat.n_dot_l, readout.gouraud.n_dot_l, readout.phong.n_dot_l, ...)"}},
    {"claims_not_tables.toml", {"6:9: field 'claim' in step 1 must be a list of [[step.claim]] tables (got a string)"}},
    {"min_greater_than_max.toml", {"11:7: requirement 1 of step 1: min (160) is greater than max (100)"}},
    {"equals_with_min.toml",
     {"12:10: requirement 1 of step 1 has equals together with min/max (expected min and/or max, or equals alone)"}},
    {"requirement_without_condition.toml",
     {"9:1: requirement 1 of step 1 has no condition (expected min and/or max, or equals)"}},
    {"range_on_choice.toml",
     {"10:7: requirement 1 of step 1: 'lighting' is not a number, so min/max do not apply (use equals)"}},
    {"equals_on_number.toml",
     {"11:10: requirement 1 of step 1: 'exponent' is a number, so compare it with min and/or max, not equals"}},
    {"bad_equals_value.toml",
     {"11:10: requirement 1 of step 1: equals 'blinn' is not accepted for 'lighting' (expected one of phong, "
      "blinn-phong)"}},
    {"unreachable_range.toml", {"10:7: requirement 1 of step 1 can never hold: 'exponent' lies in [1, 2048]"}},
    {"choice_no_correct.toml",
     {"6:1: the choice check of step 1 has no correct answer (mark one with correct = true)"}},
    {"choice_one_answer.toml", {"6:1: the choice check of step 1 needs at least 2 answers (got 1)"}},
    {"unknown_answer_field.toml",
     {"13:1: unknown field 'corect' in answer 2 of step 1 (did you mean 'correct'? accepted: text, correct, "
      "explanation)"}},
    {"several_errors.toml",
     {"2:1: unknown field 'sumary' at the top of the lesson (did you mean 'summary'? accepted: title, summary, step)",
      "7:14: step 1 highlight: unknown parameter 'shadin' (did you mean 'shading'? see `shadelab params` for the "
      "accepted names)",
      "9:11: step 1 state: shading: 'gourad' is not accepted: expected one of flat, gouraud, phong",
      "10:8: step 1 state: mesh '../outside.obj' leaves the lesson's folder (OBJ paths must stay inside the folder "
      "of the lesson file)",
      "12:1: missing field 'title' in step 2 (expected a string)",
      "14:8: field 'pick' in step 2 must be 3 finite numbers [x, y, z] in object coordinates (got 2 values)",
      "15:1: the choice check of step 2 needs at least 2 answers (got 1)"}},
};

std::vector<std::string> with_file(const fs::path& file, const std::vector<std::string>& errors) {
    std::vector<std::string> full;
    for (const std::string& e : errors) full.push_back(file.string() + ":" + e);
    return full;
}

}  // namespace

TEST(LessonParser, GoodLessonParsesWithEveryField) {
    const fs::path file = kLessons / "good" / "blinn_phong.toml";
    const LessonLoadResult result = load_lesson(file);
    ASSERT_TRUE(result.errors.empty()) << result.errors.front();
    ASSERT_TRUE(result.lesson);
    const Lesson& lesson = *result.lesson;
    EXPECT_EQ(lesson.title, "Blinn-Phong and the halfway vector");
    EXPECT_EQ(lesson.summary, "Why h = (l+v)/|l+v|, and why alpha' is about 4 alpha.");
    EXPECT_EQ(lesson.source, file);
    ASSERT_EQ(lesson.steps.size(), 3u);

    const Step& first = lesson.steps[0];
    EXPECT_EQ(first.title, "The halfway vector");
    EXPECT_EQ(first.text, "# The halfway vector\n*Blinn* uses h = (l + v)/‖l + v‖ and `n·h` instead of `r·v`.\n");
    EXPECT_EQ(first.teacher_notes, "Ask the class first where they expect the highlight.");
    EXPECT_EQ(first.highlight, (std::vector<std::string>{"lighting", "blinn_exponent"}));
    EXPECT_EQ(first.pick, glm::vec3(0.35f, 0.45f, 0.82f));
    const std::vector<Assignment> state{
        {"lighting", "blinn-phong"},        {"exponent", "32"},          {"camera.eye", "0,0,3"},
        {"camera.target", "0,0.5,0"},       {"show.lobe_plot", "true"},  {"material.ks", "0.75"},
        {"mesh", "models/tetrahedron.obj"}, {"light1.attach", "camera"},
    };
    EXPECT_EQ(first.state, state);  // in the order of the file, whatever the TOML spelling
    ASSERT_TRUE(first.check && std::holds_alternative<Task>(*first.check));
    const Task& task = std::get<Task>(*first.check);
    EXPECT_EQ(task.task, "Make the Blinn-Phong highlight as small as the Phong one.");
    EXPECT_EQ(task.success, "Yes: with alpha' near 4 alpha the two lobes match.");
    EXPECT_EQ(task.hint, "Drag alpha' up; compare with the lobe plot.");
    const std::vector<Requirement> requirements{
        {"blinn_exponent", 100.0f, 160.5f, std::nullopt},
        {"lighting", std::nullopt, std::nullopt, "blinn-phong"},
        {"show.lobe_plot", std::nullopt, std::nullopt, "on"},  // normalised to the text form
        {"readout.n_dot_h", 0.9f, std::nullopt, std::nullopt},
    };
    EXPECT_EQ(task.requirements, requirements);

    const Step& second = lesson.steps[1];
    EXPECT_EQ(second.state, (std::vector<Assignment>{{"scale", "1,0.5,1"}, {"normal_transform", "model"}}));
    EXPECT_FALSE(second.pick);
    ASSERT_TRUE(second.check && std::holds_alternative<Question>(*second.check));
    const Question expected_question{"Which matrix transforms normals correctly?",
                                     {{"M", false, "M tilts normals under a nonuniform scale."},
                                      {"M^-T", true, "It keeps normals perpendicular to transformed tangents."}}};
    EXPECT_EQ(std::get<Question>(*second.check), expected_question);

    const Step& third = lesson.steps[2];
    EXPECT_EQ(third.title, "Over to you");
    EXPECT_TRUE(third.state.empty());
    EXPECT_TRUE(third.highlight.empty());
    EXPECT_TRUE(third.teacher_notes.empty());
    EXPECT_FALSE(third.check);
    EXPECT_TRUE(first.claims.empty());
    const std::vector<Claim> claims{{{"exponent", 1.0f, 2048.0f, std::nullopt}, 75, 1},
                                    {{"normal_transform", std::nullopt, std::nullopt, "inverse-transpose"}, 80, 1}};
    EXPECT_EQ(third.claims, claims);  // with the line and column of each [[step.claim]]
}

TEST(LessonParser, EachBadLessonGivesItsExactErrors) {
    for (const auto& [name, errors] : kBadLessons) {
        const fs::path file = kLessons / "bad" / name;
        const LessonLoadResult result = load_lesson(file);
        EXPECT_FALSE(result.lesson) << name;
        EXPECT_EQ(result.errors, with_file(file, errors)) << name;
    }
}

TEST(LessonParser, EveryBadLessonFileHasExpectedErrors) {
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(kLessons / "bad")) {
        if (entry.path().extension() != ".toml") continue;
        ++files;
        EXPECT_TRUE(kBadLessons.count(entry.path().filename().string())) << entry.path() << " has no expected errors";
    }
    EXPECT_EQ(files, kBadLessons.size());
}

TEST(LessonParser, ParseUsesTheGivenFileForMessagesAndPaths) {
    const std::string text = "title = \"T\"\n[[step]]\ntitle = \"S\"\ntext = \"x\"\n[step.state]\nmesh = \"m.obj\"\n";
    const LessonLoadResult missing = parse_lesson(text, "/no/such/folder/lesson.toml");
    EXPECT_EQ(missing.errors,
              (std::vector<std::string>{"/no/such/folder/lesson.toml:6:8: step 1 state: mesh 'm.obj' "
                                        "does not exist (OBJ paths are relative to the lesson's folder)"}));
    TempFolder folder;
    folder.write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const LessonLoadResult found = parse_lesson(text, folder.path() / "lesson.toml");
    ASSERT_TRUE(found.lesson) << found.errors.front();
    EXPECT_EQ(found.lesson->source, folder.path() / "lesson.toml");
}

TEST(LessonParser, ValuesBecomeTheParametersTextForm) {
    const LessonLoadResult result = parse_lesson(R"(title = "T"
[[step]]
title = "S"
text = "x"
[step.state]
tessellation = 12
material.kd = 0.25
show.heatmap = false
scale = [1, -2.5, 3]
"light1.color" = "1, 0.5, 0"
[step.state.camera]
fov = 60
)",
                                                 "lesson.toml");
    ASSERT_TRUE(result.lesson) << result.errors.front();
    const std::vector<Assignment> expected{{"tessellation", "12"},        {"material.kd", "0.25"},
                                           {"show.heatmap", "false"},     {"scale", "1,-2.5,3"},
                                           {"light1.color", "1, 0.5, 0"}, {"camera.fov", "60"}};
    EXPECT_EQ(result.lesson->steps[0].state, expected);
}

TEST(LessonParser, OtherWrongShapesAreReported) {
    const LessonLoadResult result = parse_lesson(R"(title = "T"
step = 3
)",
                                                 "x.toml");
    EXPECT_EQ(result.errors, (std::vector<std::string>{
                                 "x.toml:2:8: field 'step' at the top of the lesson must be a list of [[step]] tables "
                                 "(got an integer)"}));
    const LessonLoadResult in_step = parse_lesson(R"(title = "T"
[[step]]
title = "S"
text = "x"
highlight = "lighting"
state = 1
check = "task"
[[step]]
title = "S"
text = "x"
[step.state]
camera.eye = 2024-01-01
scale = [1, "2", 3]
)",
                                                  "x.toml");
    EXPECT_EQ(in_step.errors,
              (std::vector<std::string>{
                  "x.toml:5:13: field 'highlight' in step 1 must be a list of parameter names (got a string)",
                  "x.toml:6:9: field 'state' in step 1 must be a table ([step.state]) (got an integer)",
                  "x.toml:7:9: field 'check' in step 1 must be a table ([step.check]) (got a string)",
                  "x.toml:12:14: step 2 state: 'camera.eye' is a date (accepted: a string, number, boolean or list "
                  "of numbers)",
                  "x.toml:13:9: step 2 state: 'scale' is a list (accepted: a string, number, boolean or list of "
                  "numbers)",
              }));
}

TEST(LessonParser, MissingFileCannotBeOpened) {
    const fs::path file = kLessons / "no_such_lesson.toml";
    EXPECT_EQ(load_lesson(file).errors,
              (std::vector<std::string>{file.string() + ": cannot open: No such file or directory"}));
    EXPECT_EQ(load_lesson(kLessons).errors,
              (std::vector<std::string>{kLessons.string() + ": cannot open: it is a directory, not a lesson file"}));
}

TEST(LessonParser, ATypoInACheckIsReportedOnce) {
    const LessonLoadResult result = parse_lesson(R"(title = "T"
[[step]]
title = "S"
text = "x"
[step.check]
type = "task"
task = "Raise alpha."
[[step.check.require]]
key = "exponent"
minn = 100
[[step.check.require]]
key = "readout.angle_n_l"
min = 200
[[step.check.require]]
key = "readout.hit"
equals = [1]
)",
                                                 "x.toml");
    EXPECT_EQ(result.errors,
              (std::vector<std::string>{
                  "x.toml:10:1: unknown field 'minn' in requirement 1 of step 1 (did you mean 'min'? accepted: key, "
                  "min, max, equals)",
                  "x.toml:12:7: requirement 2 of step 1 can never hold: 'readout.angle_n_l' lies in [0, 180]",
                  "x.toml:16:10: field 'equals' in requirement 3 of step 1 must be a string, number or boolean (got a "
                  "list)",
              }));
}
