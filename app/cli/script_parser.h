// Reading a test script for `shadelab script` (script_runner.h runs it). The whole script is read
// and checked before anything runs, lessons and state files included, so a bad script writes
// nothing; every problem is one line, "FILE:LINE: what is wrong (what is accepted)".
//
// One action a line; '#' starts a comment; blank lines are ignored; relative paths (lessons, state
// files, OBJ meshes in `set mesh=...`) start at the script's folder. Pixels are framebuffer pixels
// from the top-left corner.
//
//   size WxH                        the window, default 1280x800; only before every other action
//   lesson FILE [step N]            open a lesson in the lesson pane at step N (from 1; default 1);
//                                   progress is never loaded or saved
//   set KEY=VALUE...                assignments as --set takes them (no spaces inside one)
//   state FILE                      a file of KEY=VALUE lines
//   panel on|off                    show or hide the panels (as the Tab key does)
//   click X Y [right]               move there, press the button for a frame, release it for a frame
//   drag X1 Y1 X2 Y2 [right|shift] [steps N]
//                                   press at X1,Y1 (left button by default; shift+left pans), move to
//                                   X2,Y2 in N steps (default 8, at most 1000) of a frame each, release
//   scroll N [at X Y]               turn the wheel N notches (negative: towards you) over X,Y, by
//                                   default the middle of the 3D view
//   key NAME...                     key presses, one frame each, into the queue the window fills:
//                                   a..z, 0..9, tab, escape (esc), space, left, right, pageup,
//                                   pagedown, f1, slash, and shift+NAME, ctrl+NAME (shift+slash is ?)
//   step next|previous|reset|N      lesson navigation through the player (N from 1)
//   answer N                        choose answer N (from 1) of the current step's question
//   frame [N]                       run N frames (default 1, at most 1000)
//   capture FILE.png                a settled frame of the whole window to the output folder
//   expect KEY=VALUE                a state key (`shadelab params`) or readout key (readout.n_dot_l,
//   expect KEY != VALUE               readout.r_dot_v, ...) has, or has not, this value; numbers
//   expect KEY MIN..MAX               that are not integers are compared with ranges only
//   expect KEY >= X | KEY <= X
//   expect picked | nothing-picked  whether a point is picked
//   expect step N                   the lesson shows step N (from 1)
//   expect check passed|failing     the current step's task, as the lesson pane evaluated it
//   expect answer right|wrong       the answer chosen for the current step's question
//
// Frames: one frame runs before the first action. Every action that changes something runs at
// least one frame after it (set, state, lesson, panel, step and answer exactly one; the mouse and
// key actions the frames above), so the next line sees its effect: the state, the readout at the
// pick and the lesson pane's verdict. `expect` runs no frame; `capture` runs the three frames
// ImGui's layout needs to settle. A script thus runs a bounded number of frames.
#pragma once
#include "cli/script_actions.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct ScriptParseResult {
    std::optional<Script> script;      // set only when errors is empty
    std::vector<std::string> errors;   // in the order of the file
};

// Reads the script file, then the lessons and state files it names.
ScriptParseResult load_script(const std::filesystem::path& file);

// file names the script in messages and is where its relative paths start from.
ScriptParseResult parse_script(std::string_view text, const std::filesystem::path& file);

}  // namespace shadelab
