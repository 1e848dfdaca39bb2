// `shadelab new-lesson`: starts a lesson that check-lesson accepts, never over an existing file;
// and a view copied as a step, appended to it, still passes check-lesson.
#include "cli/cli_fixture.h"
#include "core/lab_state.h"
#include "lessons/step_writer.h"

#include <fstream>
#include <gtest/gtest.h>

namespace shadelab::test {

TEST_F(CliTest, NewLessonStartsALessonThatCheckLessonAccepts) {
    const auto r = shadelab({"new-lesson", "intro_to-blinn.toml"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_file(path("intro_to-blinn.toml")).find("title = \"Intro to blinn\"\n"), std::string::npos);
    const auto checked = shadelab({"check-lesson", "intro_to-blinn.toml"});
    EXPECT_EQ(checked.exit_code, 0) << checked.err;
    EXPECT_NE(checked.out.find(": ok, 1 steps"), std::string::npos) << checked.out;
}

TEST_F(CliTest, AViewAppendedToANewLessonPassesCheckLesson) {
    ASSERT_EQ(shadelab({"new-lesson", "written.toml", "--title", "Written from the lab"}).exit_code, 0);
    LabState s;
    s.lighting = Lighting::BlinnPhong;
    s.scale = {2.0f, 0.5f, 1.0f};
    s.normal_transform = NormalTransform::Model;
    s.light_count = 2;
    s.lights[1].type = LightType::Directional;
    s.camera.eye = {1.0f, 1.5f, 2.5f};
    s.show.heatmap = s.show.normals = true;
    s.pick = Pick{true, {0.0f, 0.6f, 0.8f}};
    std::ofstream(path("written.toml"), std::ios::app) << "\n" << lesson_step_toml(s, {"normal_transform", "scale"});
    const auto checked = shadelab({"check-lesson", "written.toml"});
    EXPECT_EQ(checked.exit_code, 0) << checked.err;
    EXPECT_NE(checked.out.find(": ok, 2 steps"), std::string::npos) << checked.out;
}

TEST_F(CliTest, NewLessonNeverOverwritesAFile) {
    write_input("taken.toml", "my own lesson\n");
    EXPECT_BAD_INPUT(shadelab({"new-lesson", "taken.toml"}),
                     "'taken.toml' already exists: new-lesson never overwrites");
    EXPECT_EQ(read_file(path("taken.toml")), "my own lesson\n");
    EXPECT_BAD_INPUT(shadelab({"new-lesson", "notes.txt"}), "a lesson file's name ends in .toml");
    EXPECT_BAD_INPUT(shadelab({"new-lesson"}), "name the lesson file to start");
}

}  // namespace shadelab::test
