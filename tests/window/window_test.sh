#!/usr/bin/env bash
# The real window under Xvfb: (1) window/headless parity: a state rendered in the window, with one
# light and with three, equals `render --ui` of the same state; (2) mouse input through the X
# server and GLFW: a drag on empty space orbits the camera, a click on the sphere picks it, a key
# switches the shading, Ctrl+Q quits and the state is saved; (3) a lesson: arrow and page keys
# change steps, progress is saved, and the next session resumes where the student left off; (4) F12
# saves a picture of the window's size into the XDG pictures folder; (5) the compare view: parity
# (two halves, and the shading in three bands),
# the D key and a drag of its divider. Every
# step waits on a condition (the window's pixels on the X server's screen, the progress file), for
# a bounded time; none sleeps.
# Usage: window_test.sh SHADELAB_EXE COMPARE_EXE WORK_DIR
set -euo pipefail
shadelab=$1 compare=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 90 120

state=(--set pick.active=on --set pick.position=0.4,0.5,0.768 --set shading=gouraud --set tessellation=24
       --set show.lobe_plot=on)

# Several lights: a directional one selected (its l, r, h at the pick, its controls in the panel).
lights=("${state[@]}" --set lights=3 --set light.selected=2 --set light2.type=directional
        --set light2.position=-1,0.5,1 --set light3.attach=camera)

# A normal map lit in tangent space, with the tangent frame at the pick.
mapped=(--set pick.active=on --set pick.position=0.4,0.5,0.768 --set normal_map=bumps --set space=tangent
        --set show.tangent_frame=on)

# --- 1. parity -------------------------------------------------------------------------------
parity() {   # NAME STATE...: the window's frame equals `render --ui` of the same state
    local name=$1
    shift
    timeout 120 "$shadelab" --size 1000x700 "$@" --screenshot "$work/$name-window.png"
    timeout 120 "$shadelab" render --ui --size 1000x700 "$@" --out "$work/$name-headless.png"
    "$compare" "$work/$name-headless.png" "$work/$name-window.png" "$work/$name-diff.png" ||
        fail "window and headless renders of $name differ (see $work)"
}
parity one-light "${state[@]}"
parity three-lights "${lights[@]}"
parity tangent-space "${mapped[@]}"
echo "parity: window and headless frames match, with one light, with three, and with a normal map in tangent space"

# --- 2. mouse input through the window ---------------------------------------------------------
# ImGui samples the mouse once a frame, so each step waits until the window shows its effect: a
# press, moves and a release sent faster than a frame would read as one click. The 3D view is the
# left 620 pixels, its background magenta here; the unit sphere sits in its middle (x 310, y 350).
magenta=ff00ff
start_window 60 --size 1000x700 --set pick.active=off --set background=1,0,1 --save-state "$work/after.state"
wait_for 60 pixel_is 5 5 $magenta   # the first frame is drawn (its shaders compiled)
centre() { pixel 310 350; }
# Tab hides both panels and shows them again: a frame that shows each has read every event before it.
all_events_read() {
    xdotool key Tab
    wait_for 30 pixel_is 990 350 $magenta
    xdotool key Tab
    wait_for 30 pixel_is_not 990 350 $magenta
}
# A left drag on empty space orbits: the sphere's centre changes colour. The press may reach ImGui in
# the frame of the first moves (the drag then starts there), so move on until the orbit shows.
before=$(centre)
xdotool mousemove 200 60 mousedown 1
for x in 180 160 140 120 100 80 60 40; do
    xdotool mousemove "$x" 60
    poll 5 pixel_is_not 310 350 "$before" && break
done
xdotool mouseup 1
all_events_read   # the release too, or the click below would extend the drag
orbited=$(centre)
[[ $orbited != "$before" ]] || fail "the drag did not change the view"
xdotool key 1   # a shortcut: flat shading (a quick tap, shorter than a frame, must count)
wait_for 30 pixel_is_not 310 350 "$orbited"
flat=$(centre)
xdotool mousemove 310 350 click 1   # a pick there: its gizmos cover the centre
wait_for 30 pixel_is_not 310 350 "$flat"
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $?"

grep -q '^pick.active=on$' "$work/after.state" || fail "the click did not pick the sphere"
grep -q '^shading=flat$' "$work/after.state" || fail "the key 1 did not switch to flat shading"
eye=$(sed -n 's/^camera.eye=//p' "$work/after.state")
[[ $eye != "0,0,3" ]] || fail "the drag did not orbit the camera (camera.eye=$eye)"
position=$(sed -n 's/^pick.position=//p' "$work/after.state")
awk -F, -v p="$position" 'BEGIN { split(p, c, ","); r = sqrt(c[1]^2 + c[2]^2 + c[3]^2); exit !(r > 0.98 && r < 1.02) }' \
    || fail "the picked point $position is not on the unit sphere"
echo "input: orbit moved the eye to $eye, the click picked $position, the key 1 chose flat shading"

# --- 3. a lesson: steps on the keys, progress saved, and the next session resumes there ----------
lesson="$(cd "$(dirname "$0")/../.." && pwd)/lessons/04-flat-gouraud-phong.toml"
export XDG_DATA_HOME="$work/data"
start_window 60 --size 1000x700 --lesson "$lesson"
# Each step is saved as it is shown: wait for it before the next key (steps count from 0 there).
progress=$work/data/shadelab/progress.toml
at_step() { grep -qx "step_reached = $1" "$progress" 2>/dev/null; }
for key_and_step in Right:1 Right:2 Next:3 Prior:2 Left:1; do   # steps 2 3 4 3 2
    xdotool key "${key_and_step%:*}"
    wait_for 30 at_step "${key_and_step#*:}"
done
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab --lesson exited with status $?"
at_step 1 || fail "the progress file does not say step 2 after quitting: $(cat "$progress" 2>&1)"
# Reopened without --step, the lesson resumes at step 2: the same pixels as that step headless.
xdotool mousemove 1599 999   # off the window again: a hovered widget would differ
timeout 120 "$shadelab" --size 1000x700 --lesson "$lesson" --screenshot "$work/lesson-window.png"
timeout 120 "$shadelab" render --ui --size 1000x700 --lesson "$lesson" --step 2 --out "$work/lesson-headless.png"
"$compare" "$work/lesson-headless.png" "$work/lesson-window.png" "$work/lesson-diff.png" ||
    fail "the resumed lesson differs from step 2 rendered headless (see $work)"
echo "lesson: the arrow and page keys moved through the steps, progress was saved and resumed at step 2"

# --- 4. F12 saves a picture into the pictures folder that user-dirs.dirs names -----------------
pictures=$work/pictures
mkdir -p "$pictures" "$work/config"
printf 'XDG_PICTURES_DIR="%s"\n' "$pictures" >"$work/config/user-dirs.dirs"
XDG_CONFIG_HOME=$work/config timeout 60 "$shadelab" --size 1000x700 --set background=1,0,1 >"$work/export.log" &
app=$!
window=$(xdotool search --sync --onlyvisible --name '^ShadeLab$' | head -1)
xdotool windowmove --sync "$window" 0 0
xdotool windowfocus --sync "$window"
wait_for 60 pixel_is 5 5 $magenta
exported() { compgen -G "$pictures/shadelab-*.png" >/dev/null; }
xdotool key F12
wait_for 60 exported
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $? after F12"
picture=$(compgen -G "$pictures/shadelab-*.png" | head -1)
[[ $(basename "$picture") =~ ^shadelab-[0-9]{8}-[0-9]{6}\.png$ ]] || fail "F12 wrote $picture"
size=$(od -An -tu4 --endian=big -j16 -N8 "$picture" | xargs)
[[ $size == "1000 700" ]] || fail "F12's picture is $size, not the window's 1000 700"
grep -qF "Saved $picture (1000x700)" "$work/export.log" || fail "shadelab did not say where F12 saved: $(cat "$work/export.log")"
echo "export: F12 saved $(basename "$picture") (1000x700) into the XDG pictures folder"

# --- 5. the compare view: the window equals `render --ui`; D turns it on, its divider drags ------
parity compare-lighting "${state[@]}" --set compare.what=lighting --set compare.left.blinn_exponent=128
parity compare-three-shadings "${state[@]}" --set compare.what=shading --set compare.three=on
start_window 60 --size 1000x700 --set background=1,0,1 --set normal_transform=model \
    --save-state "$work/compare.state"
wait_for 60 pixel_is 5 5 $magenta
# The divider halves the 620-pixel view: x 310, drawn from the top of the view to its bottom.
pixel_is 310 650 $magenta || fail "a divider is drawn before D"
xdotool key d
wait_for 30 pixel_is_not 310 650 $magenta
# A press on the divider drags it (within its grip, 8 pixels, even if the press is read a move late).
xdotool mousemove 310 650 mousedown 1
xdotool mousemove 316 650
wait_for 30 pixel_is_not 317 650 $magenta
for x in 340 370 400; do
    xdotool mousemove "$x" 650
    wait_for 30 pixel_is_not "$x" 650 $magenta
done
xdotool mouseup 1
all_events_read
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $? after the compare view"
grep -qx 'compare.what=normal_transform' "$work/compare.state" || fail "D did not turn on the normal transforms' comparison"
divider=$(sed -n 's/^compare.divider=//p' "$work/compare.state")
awk -v d="$divider" 'BEGIN { exit !(d > 0.62 && d < 0.67) }' || fail "the divider went to $divider, not 400/620"
echo "compare: window and headless agree (the lighting in two halves, the shading in three bands), D turned the compare view on, the divider was dragged to $divider"
