// OBJ paths in lessons: relative to the lesson's folder and never outside it ("..", absolute
// paths, symlinks that lead out).
#include "lessons/lesson_parser.h"
#include "lessons/lesson_paths.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

// The lesson folder holds lesson/inside.obj and lesson/models/m.obj; outside/x.obj is next to it.
struct Folders {
    TempFolder root;
    fs::path lesson = root.path() / "lesson" / "lesson.toml";
    Folders() {
        root.write("lesson/inside.obj", kTriangle);
        root.write("lesson/models/m.obj", kTriangle);
        root.write("outside/x.obj", kTriangle);
        root.write("lesson/lesson.toml", "");
    }
};

}  // namespace

TEST(LessonPaths, BuiltInShapesAndFilesInsideTheFolderAreAccepted) {
    Folders f;
    for (const char* mesh : {"sphere", "teapot", "inside.obj", "models/m.obj", "models/../inside.obj", "./inside.obj"})
        EXPECT_EQ(check_lesson_mesh(f.lesson, mesh), std::nullopt) << mesh;
}

TEST(LessonPaths, PathsLeavingTheFolderAreRefused) {
    Folders f;
    const std::string leaves = " leaves the lesson's folder (OBJ paths must stay inside the folder of the lesson file)";
    EXPECT_EQ(check_lesson_mesh(f.lesson, "../outside/x.obj"), "mesh '../outside/x.obj'" + leaves);
    EXPECT_EQ(check_lesson_mesh(f.lesson, "models/../../outside/x.obj"), "mesh 'models/../../outside/x.obj'" + leaves);
    const std::string absolute = (f.root.path() / "outside" / "x.obj").string();
    EXPECT_EQ(check_lesson_mesh(f.lesson, absolute),
              "mesh '" + absolute + "' is an absolute path (OBJ paths are relative to the lesson's folder)");
    // A folder named like the lesson's folder but beside it is outside too.
    f.root.write("lesson2/y.obj", kTriangle);
    EXPECT_EQ(check_lesson_mesh(f.lesson, "../lesson2/y.obj"), "mesh '../lesson2/y.obj'" + leaves);
}

TEST(LessonPaths, SymlinksLeadingOutsideAreRefused) {
    Folders f;
    fs::create_directory_symlink(f.root.path() / "outside", f.root.path() / "lesson" / "linked");
    fs::create_symlink(f.root.path() / "outside" / "x.obj", f.root.path() / "lesson" / "file_link.obj");
    EXPECT_EQ(
        check_lesson_mesh(f.lesson, "linked/x.obj"),
        "mesh 'linked/x.obj' leaves the lesson's folder (OBJ paths must stay inside the folder of the lesson file)");
    EXPECT_EQ(check_lesson_mesh(f.lesson, "file_link.obj"),
              "mesh 'file_link.obj' leaves the lesson's folder (OBJ paths must stay inside the folder of the lesson "
              "file)");
    // A symlink that stays inside is fine.
    fs::create_symlink(f.root.path() / "lesson" / "inside.obj", f.root.path() / "lesson" / "alias.obj");
    EXPECT_EQ(check_lesson_mesh(f.lesson, "alias.obj"), std::nullopt);
}

TEST(LessonPaths, OtherProblemsAreNamed) {
    Folders f;
    fs::create_directory(f.root.path() / "lesson" / "folder.obj");
    EXPECT_EQ(check_lesson_mesh(f.lesson, "folder.obj"), "mesh 'folder.obj' is not a file (expected an .obj file)");
    EXPECT_EQ(
        check_lesson_mesh(f.lesson, "bunny.ply"),
        "mesh 'bunny.ply' is not accepted (expected sphere, torus, cube, plane, teapot or a path to an .obj file)");
    EXPECT_EQ(check_lesson_mesh(f.lesson, "gone.obj"),
              "mesh 'gone.obj' does not exist (OBJ paths are relative to the lesson's folder)");
}

TEST(LessonPaths, TheParserRefusesEscapesWithFileAndLine) {
    Folders f;
    fs::create_directory_symlink(f.root.path() / "outside", f.root.path() / "lesson" / "linked");
    const fs::path file = f.root.write("lesson/lesson.toml", "title = \"T\"\n[[step]]\ntitle = \"S\"\ntext = \"x\"\n"
                                                             "[step.state]\nmesh = \"linked/x.obj\"\n");
    EXPECT_EQ(load_lesson(file).errors,
              (std::vector<std::string>{file.string() +
                                        ":6:8: step 1 state: mesh 'linked/x.obj' leaves the lesson's "
                                        "folder (OBJ paths must stay inside the folder of the lesson file)"}));
}

TEST(LessonPaths, ResolvedAgainstTheLessonsFolder) {
    EXPECT_EQ(resolve_lesson_mesh("/a/b/lesson.toml", "models/m.obj"), "/a/b/models/m.obj");
    EXPECT_EQ(resolve_lesson_mesh("lesson.toml", "m.obj"), "./m.obj");
    EXPECT_EQ(resolve_lesson_mesh("/a/b/lesson.toml", "torus"), "torus");
    EXPECT_EQ(lesson_folder("lesson.toml"), fs::path("."));
}
