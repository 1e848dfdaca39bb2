#!/usr/bin/env bash
# The teacher notes window under Xvfb, beside a 1920x1080 class view: --presenter-notes opens it at
# the lesson's step (its title names the step), it shows that step's notes (text on its pixels),
# it follows a step key pressed in the class view, a step key pressed in it moves the lesson, and
# T closes it; notes longer than the window scroll with the mouse wheel over it; `--present
# --monitor 9` lists the monitors GLFW reports and exits 2. Every step waits on a condition (a
# window title, the screen's pixels), for a bounded time; none sleeps.
# Usage: presenter_test.sh SHADELAB_EXE LESSON.toml LONG_NOTES_LESSON.toml WORK_DIR
set -euo pipefail
shadelab=$1 lesson=$2 long_notes=$3 work=$4
rm -rf "$work" && mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"   # Mesa's JIT, as in window_test.sh

# wait_for SECONDS CMD...: runs CMD until it succeeds; after SECONDS the test fails naming it.
wait_for() {
    local deadline=$((SECONDS + $1))
    shift
    until "$@"; do
        ((SECONDS < deadline)) || fail "waited for: $*"
        sleep 0.02
    done
}

source "$(dirname "$0")/xvfb.sh"
start_xvfb 3200x1080 130 160
xdotool mousemove 3199 1079

# text_in X Y W H: the screen's rectangle holds text: at least 0.5 % of its pixels differ from its
# commonest colour (the background), as glyphs do. The screen is Xvfb's XWD file (window_test.sh).
text_in() {
    python3 - "$work/screen/Xvfb_screen0" "$@" <<'EOF'
import struct, sys, collections
path, x, y, w, h = sys.argv[1], *map(int, sys.argv[2:])
data = open(path, "rb").read()
header_size, row_bytes, colours = struct.unpack(">I", data[0:4])[0], struct.unpack(">I", data[48:52])[0], struct.unpack(">I", data[76:80])[0]
start = header_size + 12 * colours
count = collections.Counter()
for row in range(y, y + h):
    line = data[start + row * row_bytes + 4 * x: start + row * row_bytes + 4 * (x + w)]
    count.update(line[i:i + 3] for i in range(0, len(line), 4))
background = count.most_common(1)[0][1]
sys.exit(0 if (w * h - background) >= 0.005 * w * h else 1)
EOF
}
# The notes' rectangle changed since `regions save` kept it (tests/window/screen_regions.py).
regions() { python3 "$(dirname "$0")/screen_regions.py" "$1" "$work/screen/Xvfb_screen0" "${@:2}"; }
notes_moved() { (($(regions differs "$work/notes-before.json") > 0)); }
title_is() { xdotool search --name "^ShadeLab notes: step $1 of " >/dev/null; }

# open_class_and_notes ARGS...: shadelab with the notes window (its pid in $app), the class view
# at the left of the screen ($class_view), the notes right of it ($notes).
open_class_and_notes() {
    timeout 60 "$shadelab" --size 1920x1080 --presenter-notes "$@" &
    app=$!
    class_view=$(xdotool search --sync --onlyvisible --name '^ShadeLab$' | head -1)
    notes=$(xdotool search --sync --onlyvisible --name '^ShadeLab notes' | head -1)
    xdotool windowmove --sync "$class_view" 0 0
    xdotool windowmove --sync "$notes" 1920 0
}

export XDG_DATA_HOME="$work/data"
open_class_and_notes --lesson "$lesson" --step 2
wait_for 30 title_is 2
wait_for 30 text_in 1920 0 1280 720
# The step's title and notes are in the upper part, under the first line; the next step at the foot.
wait_for 30 text_in 1930 40 1260 200

xdotool windowfocus --sync "$class_view" key Right
wait_for 30 title_is 3
xdotool windowfocus --sync "$notes" key Next   # page down, as a remote sends it, in the notes window
wait_for 30 title_is 4
xdotool windowfocus --sync "$notes" key Left
wait_for 30 title_is 3
xdotool windowfocus --sync "$class_view" key t
wait_for 30 bash -c '! xdotool search --name "^ShadeLab notes" >/dev/null'
xdotool windowfocus --sync "$class_view" key --clearmodifiers ctrl+q
wait $app || fail "shadelab --presenter-notes exited with status $?"

# Forty lines of notes: the wheel over the notes window scrolls them (the step stays the same).
open_class_and_notes --lesson "$long_notes"
wait_for 30 title_is 1
wait_for 30 text_in 1930 120 1260 420
xdotool windowfocus --sync "$notes" mousemove --sync 2560 360
regions save "$work/notes-before.json" 1930 120 2330 540
xdotool click --repeat 3 5
wait_for 30 notes_moved
title_is 1 || fail "the wheel changed the step"
xdotool windowfocus --sync "$class_view" key --clearmodifiers ctrl+q
wait $app || fail "shadelab --presenter-notes (long notes) exited with status $?"

status=0
timeout 60 "$shadelab" --present --monitor 9 --lesson "$lesson" 2>"$work/monitor.err" || status=$?
((status == 2)) || fail "--monitor 9 exited with status $status, not 2"
grep -q "^shadelab: --monitor '9' is not accepted: expected a number from 1 to 1 or a name; GLFW reports 1 '.*' 3200x1080 (primary)$" \
    "$work/monitor.err" || fail "--monitor 9 said: $(cat "$work/monitor.err")"
echo "the notes window opened, followed the steps and moved them, its long notes scrolled; --monitor 9: $(cat "$work/monitor.err")"
