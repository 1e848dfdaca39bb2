// Test scripts (cli/script_parser.h): any text gives a script or one message per bad line, never
// a crash, each message one safe line. The script's folder holds a lesson, a state file and a
// model for its `lesson`, `state` and `set mesh=` lines to name.
#include "cli/script_parser.h"
#include "fuzz_check.h"
#include "fuzz_folder.h"

using namespace shadelab;
using namespace shadelab::fuzz;

namespace {

constexpr std::string_view kLesson = R"toml(title = "Two steps"
[[step]]
title = "A task"
text = "Make it *shine*."
[step.state]
lighting = "blinn-phong"
[step.check]
type = "task"
task = "Raise the exponent."
[[step.check.require]]
key = "blinn_exponent"
min = 100
[[step]]
title = "A question"
text = "Which?"
[step.check]
type = "choice"
question = "Which one?"
[[step.check.answer]]
text = "This"
correct = true
[[step.check.answer]]
text = "That"
)toml";

void make_folder() {
    fuzz_file("lesson.toml", kLesson);
    fuzz_file("s.state", "shading=flat\nexponent=64\n");
    fuzz_file("models/cube.obj", kCubeObj);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool made = (make_folder(), true);
    (void)made;
    const ScriptParseResult parsed = parse_script(as_text(data, size), fuzz_folder() / "fuzz.script");
    require_messages(parsed.errors);
    require(parsed.script.has_value() != !parsed.errors.empty(), "a script, or the reasons why not");
    return 0;
}
