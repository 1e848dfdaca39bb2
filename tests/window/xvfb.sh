# Sourced by the tests under Xvfb (after their fail and wait_for): start_xvfb WxH FIRST LAST starts
# a private X server on a free display number from FIRST to LAST, and exports DISPLAY. -noreset
# keeps the pointer where the test puts it (a reset, each time the last client leaves, would centre
# it over the window). The screen is also a file, $work/screen/Xvfb_screen0 (-fbdir, in XWD
# format), whose pixels say what the windows show; -nocursor keeps the pointer out of them.
start_xvfb() {
    local size=$1 n display=""
    for n in $(seq "$2" "$3"); do
        if [[ ! -e /tmp/.X$n-lock && ! -e /tmp/.X11-unix/X$n ]]; then display=:$n; break; fi
    done
    [[ -n $display ]] || fail "no free X display number"
    mkdir -p "$work/screen"
    Xvfb "$display" -screen 0 "${size}x24" -nolisten tcp -noreset -nocursor -fbdir "$work/screen" >"$work/xvfb.log" 2>&1 &
    xvfb=$!
    trap 'kill $xvfb 2>/dev/null || true' EXIT
    export DISPLAY=$display
    wait_for 30 xdotool getmouselocation
}
