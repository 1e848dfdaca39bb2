#!/usr/bin/env bash
# The code pane in the real window under Xvfb, with real input through the X server and GLFW: C
# opens it at the left edge, and B (Phong to
# Blinn-Phong lighting and back) moves the highlighted branch: the pane's left margin, where each
# highlighted line's band starts, changes each time. Which lines are highlighted for which state is
# tested headless (tests/render/test_code_listing.cpp). Every step waits on the window's pixels,
# for a bounded time; none sleeps.
# Usage: code_pane_test.sh SHADELAB_EXE WORK_DIR
set -euo pipefail
shadelab=$1 work=$2
rm -rf "$work" && mkdir -p "$work"

export XDG_STATE_HOME=$work/state   # the recent files of this test, not the user's
source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 240 249
magenta=ff00ff

# The colours down a column of the screen.
column() {
    local y out=""
    for ((y = 120; y < 680; y += 4)); do out+="$(pixel "$1" "$y") "; done
    echo "$out"
}
column_is_not() { [[ $(column "$1") != "$2" ]]; }

start_window 90 --size 1000x700 --set background=1,0,1 --set pick.active=off --save-state "$work/after.state"
wait_for 60 pixel_is 100 60 $magenta   # the first frame: the view starts at the left edge
xdotool key c
wait_for 30 pixel_is_not 100 60 $magenta   # the pane is docked there now
wait_for 30 pixel_is 400 60 $magenta       # and the view is right of it
margin=12                                  # inside the pane, left of its line numbers
phong=$(column $margin)
xdotool key b   # Blinn-Phong: its branch is taken now
wait_for 30 column_is_not $margin "$phong"
blinn=$(column $margin)
xdotool key b   # and back: the Phong branch again
wait_for 30 column_is_not $margin "$blinn"
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $?"
grep -q '^show.code=on$' "$work/after.state" || fail "C did not turn show.code on"
grep -q '^lighting=phong$' "$work/after.state" || fail "the two B presses did not come back to Phong"
echo "code pane: C opened it, B moved the highlighted branch there and back"
