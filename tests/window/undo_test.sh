#!/usr/bin/env bash
# Undo and redo in the real window under Xvfb, with real input through the X server and GLFW: an
# orbit drag over many frames is one undo step, a key another; Ctrl+Z takes them back one at a time
# (the screen shows each earlier state again, pixel for pixel), Ctrl+Shift+Z does one again, and
# the state saved at the end is that one. Every step waits on the window's pixels, for a bounded
# time; none sleeps. (Dropped files: drop_test.sh, through XDND.)
# Usage: undo_test.sh SHADELAB_EXE WORK_DIR
set -euo pipefail
shadelab=$1 work=$2
rm -rf "$work" && mkdir -p "$work"

export XDG_STATE_HOME=$work/state   # the recent files of this test, not the user's
source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 270 279
# The sphere's centre and a point on its lit side: together they tell the states apart.
look() { echo "$(pixel 310 350)/$(pixel 350 300)"; }
looks() { [[ $(look) == "$1" ]]; }
looks_not() { [[ $(look) != "$1" ]]; }

magenta=ff00ff
start_window 90 --size 1000x700 --set background=1,0,1 --save-state "$work/after.state"
wait_for 60 pixel_is 5 5 $magenta
start=$(look)

# An orbit drag on empty space, moved a few pixels a frame: each move waits for the view to change.
xdotool mousemove 200 60 mousedown 1
shown=$start
for x in 180 160 140 120 100 80 60 40; do
    xdotool mousemove "$x" 60
    poll 5 looks_not "$shown" && shown=$(look)
done
xdotool mouseup 1
# The release is read once a frame shows the panels hidden and back (Tab twice).
xdotool key Tab
wait_for 30 pixel_is 990 350 $magenta
xdotool key Tab
wait_for 30 pixel_is_not 990 350 $magenta
orbited=$(look)
[[ $orbited != "$start" ]] || fail "the drag did not orbit the view"

xdotool key 1   # flat shading
wait_for 30 looks_not "$orbited"
flat=$(look)

xdotool key ctrl+z
wait_for 30 looks "$orbited"   # the key undone: the orbited view, smooth again
xdotool key ctrl+z
wait_for 30 looks "$start"     # the whole drag undone in one step
xdotool key ctrl+shift+z
wait_for 30 looks "$orbited"   # the drag again
xdotool key ctrl+shift+z
wait_for 30 looks "$flat"      # and the key
xdotool key ctrl+z
wait_for 30 looks "$orbited"
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $?"

grep -q '^shading=phong$' "$work/after.state" || fail "the last Ctrl+Z did not undo flat shading"
eye=$(sed -n 's/^camera.eye=//p' "$work/after.state")
[[ $eye != "0,0,3" ]] || fail "the redone drag is not in the saved state (camera.eye=$eye)"
echo "undo: Ctrl+Z undid a key and a whole drag, Ctrl+Shift+Z redid them, the saved state is the orbited one"
