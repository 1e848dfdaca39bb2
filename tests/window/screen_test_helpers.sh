# Sourced by the tests that watch the window's pixels under Xvfb (window_test.sh, undo_test.sh,
# reload_test.sh, code_pane_test.sh, and with panel_widgets.sh tangent_space_test.sh,
# lights_test.sh, files_test.sh, drop_test.sh), with $work set: fail, poll and wait_for; start_xvfb (xvfb.sh)
# and open_screen; and, once Xvfb runs, read_screen for pixel X Y, pixel_is and pixel_is_not.

fail() { echo "FAIL: $*" >&2; exit 1; }

# Under the sanitizers: Mesa's GLX driver allocates from its JIT-compiled shader code, whose frames
# LeakSanitizer cannot name (so no suppression can match them); memory errors are still checked.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

# poll SECONDS CMD...: runs CMD until it succeeds, for at most SECONDS; its status says which.
poll() {
    local deadline=$((SECONDS + $1))
    shift
    until "$@"; do
        ((SECONDS < deadline)) || return 1
        sleep 0.02   # between tries, to leave the CPU to the program under test
    done
}
# wait_for SECONDS CMD...: the same, and after SECONDS the test fails naming what it waited for.
wait_for() {
    local seconds=$1
    shift
    poll "$seconds" "$@" || fail "line ${BASH_LINENO[0]}: waited ${seconds} s for: $*"
}

source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"

# open_screen FIRST LAST: a 1600x1000 Xvfb on a free display from FIRST to LAST, the pointer in its
# far corner (off the windows: a hovered widget would differ) and the screen's pixels readable.
open_screen() {
    start_xvfb 1600x1000 "$1" "$2"
    xdotool mousemove 1599 999
    read_screen
}

# start_window SECONDS ARGS...: $shadelab with ARGS in the background for at most SECONDS ($app its
# pid), its window ($window) moved to the screen's top left corner and given the keyboard.
start_window() {
    timeout "$1" "$shadelab" "${@:2}" &
    app=$!
    window=$(xdotool search --sync --onlyvisible --name '^ShadeLab$' | head -1)
    xdotool windowmove --sync "$window" 0 0
    xdotool windowfocus --sync "$window"
}

# pixel X Y: the colour on the screen there, as rrggbb. The XWD header gives where the pixels start
# (after itself and the colour map) and the bytes a row; each pixel is 4 bytes, blue first.
read_screen() {
    screen=$work/screen/Xvfb_screen0
    read -r header_size row_bytes colours < <(od -An -tu4 --endian=big -N80 "$screen" | xargs | awk '{print $1, $13, $20}')
}
pixel() { od -An -tx1 -j $((header_size + 12 * colours + $2 * row_bytes + 4 * $1)) -N3 "$screen" | awk '{print $3 $2 $1}'; }
pixel_is() { [[ $(pixel "$1" "$2") == "$3" ]]; }
pixel_is_not() { [[ $(pixel "$1" "$2") != "$3" ]]; }
