#!/usr/bin/env bash
# The real window under Xvfb: (1) window/headless parity: a state rendered in the window equals
# `render --ui` of the same state; (2) mouse input through the X server and GLFW: a drag on empty
# space orbits the camera, a click on the sphere picks it, a key switches the shading, Ctrl+Q quits
# and the state is saved; (3) a lesson: arrow and page keys change steps, progress is saved, and
# the next session resumes where the student left off.
# Usage: window_test.sh SHADELAB_EXE COMPARE_EXE WORK_DIR
set -euo pipefail
shadelab=$1 compare=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

# Under the sanitizers: Mesa's GLX driver allocates from its JIT-compiled shader code, whose frames
# LeakSanitizer cannot name (so no suppression can match them); memory errors are still checked.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

# A private X server on a free display number; -noreset keeps the pointer where the test puts it
# (a reset, each time the last client leaves, would centre it over the window).
display=""
for n in $(seq 90 120); do
    if [[ ! -e /tmp/.X$n-lock && ! -e /tmp/.X11-unix/X$n ]]; then display=:$n; break; fi
done
[[ -n $display ]] || fail "no free X display number"
Xvfb "$display" -screen 0 1600x1000x24 -nolisten tcp -noreset >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
export DISPLAY=$display
for _ in $(seq 50); do xdotool getmouselocation >/dev/null 2>&1 && break; sleep 0.1; done
xdotool mousemove 1599 999   # keep the pointer off the window: hover highlights would differ

state=(--set pick.active=on --set pick.position=0.4,0.5,0.768 --set shading=gouraud --set tessellation=24
       --set show.lobe_plot=on)

# --- 1. parity -------------------------------------------------------------------------------
timeout 120 "$shadelab" --size 1000x700 "${state[@]}" --screenshot "$work/window.png"
timeout 120 "$shadelab" render --ui --size 1000x700 "${state[@]}" --out "$work/headless.png"
"$compare" "$work/headless.png" "$work/window.png" "$work/parity-diff.png" || fail "window and headless renders differ (see $work)"
echo "parity: window and headless frames match"

# --- 2. mouse input through the window ---------------------------------------------------------
timeout 60 "$shadelab" --size 1000x700 --set pick.active=off --save-state "$work/after.state" &
app=$!
window=$(xdotool search --sync --onlyvisible --name '^ShadeLab$' | head -1)
xdotool windowmove --sync "$window" 0 0
xdotool windowfocus --sync "$window"
sleep 2   # the first frames compile shaders; ImGui samples the mouse once a frame, so go slowly
# The 3D view is the left 620 pixels; the unit sphere sits in its middle (about x 310, y 350).
xdotool mousemove 40 60 mousedown 1
sleep 0.3
for x in 60 80 100 120 140 160; do xdotool mousemove "$x" 60; sleep 0.1; done
sleep 0.3
xdotool mouseup 1
sleep 0.3
xdotool mousemove 310 350 mousedown 1
sleep 0.3
xdotool mouseup 1
sleep 0.5
xdotool key 1   # a shortcut: flat shading (a quick tap, shorter than a frame, must count)
sleep 0.3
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
lesson="$(cd "$(dirname "$0")/../.." && pwd)/lessons/02-flat-gouraud-phong.toml"
export XDG_DATA_HOME="$work/data"
timeout 60 "$shadelab" --size 1000x700 --lesson "$lesson" &
app=$!
window=$(xdotool search --sync --onlyvisible --name '^ShadeLab$' | head -1)
xdotool windowmove --sync "$window" 0 0
xdotool windowfocus --sync "$window"
sleep 2
for key in Right Right Next Prior Left; do xdotool key "$key"; sleep 0.3; done   # steps 2 3 4 3 2
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab --lesson exited with status $?"
grep -q '^step_reached = 1$' "$work/data/shadelab/progress.toml" ||
    fail "the progress file does not say step 2: $(cat "$work/data/shadelab/progress.toml" 2>&1)"
# Reopened without --step, the lesson resumes at step 2: the same pixels as that step headless.
xdotool mousemove 1599 999   # off the window again: a hovered widget would differ
timeout 120 "$shadelab" --size 1000x700 --lesson "$lesson" --screenshot "$work/lesson-window.png"
timeout 120 "$shadelab" render --ui --size 1000x700 --lesson "$lesson" --step 2 --out "$work/lesson-headless.png"
"$compare" "$work/lesson-headless.png" "$work/lesson-window.png" "$work/lesson-diff.png" ||
    fail "the resumed lesson differs from step 2 rendered headless (see $work)"
echo "lesson: the arrow and page keys moved through the steps, progress was saved and resumed at step 2"
