// Running a parsed script (script_parser.h) on a headless lab: its actions in order, the frames
// they need, captures to the output folder, and every expectation judged and counted. A failed
// expectation is reported and the script goes on; a script that cannot go on (script_expect.h's
// ScriptError) or a capture that cannot be written stops it, and the captures it wrote (and the
// folders made for them) are removed: a script that stops with status 2 leaves nothing behind.
#pragma once
#include "cli/script_actions.h"
#include "platform/headless_lab.h"

#include <filesystem>
#include <ostream>

namespace shadelab {

struct ScriptOutcome {
    int exit_code = 0;     // cli/exit_codes.h: 0 all held, 1 an expectation failed, 2 stopped
    int expectations = 0;  // judged
    int failed = 0;
    int captures = 0;
};

// Messages go to err, one line each, "FILE:LINE: ...". The lab shows the default state at first.
ScriptOutcome run_script(const Script& script, HeadlessLab& lab, const std::filesystem::path& out_dir,
                         std::ostream& err);

}  // namespace shadelab
