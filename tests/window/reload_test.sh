#!/usr/bin/env bash
# The real window under Xvfb, with real input through the X server and GLFW: hot reload: a lesson
# edited on disk while the window is open shows its new state, a version that does not load leaves the last good one, and the
# fixed file is shown again. Every step waits on the window's pixels, for a bounded time; none
# sleeps. (Dropped files: drop_test.sh, through XDND.)
# Usage: reload_test.sh SHADELAB_EXE WORK_DIR
set -euo pipefail
shadelab=$1 work=$2
rm -rf "$work" && mkdir -p "$work"

export XDG_STATE_HOME=$work/state   # the recent files of this test, not the user's
source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 250 259
magenta=ff00ff

# --- 2. hot reload: the lesson file edited while the window shows it -------------------------
lesson=$work/edited.toml
write_lesson() {   # BACKGROUND [EXTRA STATE LINE]: a one-step lesson with that background
    printf 'title = "Edited"\n[[step]]\ntitle = "One"\ntext = "Watch the background."\n[step.state]\nbackground = "%s"\n%s\n' \
        "$1" "${2:-}" >"$lesson.tmp"
    mv "$lesson.tmp" "$lesson"   # as an editor saves: the whole file at once
}
write_lesson 1,0,1
XDG_DATA_HOME=$work/data start_window 90 --size 1000x700 --lesson "$lesson" --save-state "$work/reloaded.state"
xdotool key Tab   # the panels away: the view fills the window
wait_for 60 pixel_is 5 5 $magenta
write_lesson 0,1,0
wait_for 30 pixel_is 5 5 00ff00   # reloaded, with no input at all
write_lesson 1,1,0 'exponent = "lots"'   # does not load
xdotool key Tab                          # frames after it: the panels with the lesson pane's error ...
wait_for 30 pixel_is_not 990 350 00ff00
xdotool key Tab                          # ... and away again
wait_for 30 pixel_is 990 350 00ff00
pixel_is 5 5 00ff00 || fail "a lesson that does not load replaced the last good one"
write_lesson 0,0,1
wait_for 30 pixel_is 5 5 0000ff   # fixed: shown again
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab --lesson exited with status $?"
grep -q '^background=0,0,1$' "$work/reloaded.state" || fail "the reloaded step's state was not the lab's"
echo "reload: the edited lesson showed its new state, a broken version kept the last good one, the fixed one was shown"
