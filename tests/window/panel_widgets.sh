# Sourced by the tests that drive the panel with real input under Xvfb (after screen_test_helpers.sh
# and open_screen, the window at 0,0 and 1000 pixels wide, in the dark theme): finds
# the panel's widgets on the screen (its group headers and the frames of its radio buttons, check
# boxes, combos and sliders), not at fixed places, so a line added to a group moves no click; and
# clicks them the way ImGui sees a click (press, leave, toggle_group).
# The dark theme's colours (ui/theme.cpp): the window, a collapsing header, a widget's frame, a
# radio's dot or a check mark, a slider's grab.
window_colour=180e18 header=25385e frame=212e4d mark=4296fa grab=3d85e0

regions() { python3 "$(dirname "${BASH_SOURCE[0]}")/screen_regions.py" "$1" "$screen" "${@:2}"; }
save() { regions save "$work/$1.json" "${@:2}"; }
differs() { regions differs "$work/$1.json"; }
differs_more() { (($(differs "$1") > $2)); }
differs_at_most() { (($(differs "$1") <= $2)); }

# The panel's group headers, top to bottom (their y); x 920 is clear of their titles and buttons.
# runs column|row AT FROM TO COLOUR MIN: the runs of that colour at least MIN long, as FIRST LAST.
runs() { regions runs "$1" "$2" "$3" "$4" | awk -v c="$5" -v n="$6" '$3 == c && $2 - $1 + 1 >= n {print $1, $2}'; }
# bands column|row AT FROM TO MIN COLOUR...: the same for a widget with a label on it: runs of any of
# the colours, gaps of up to 4 pixels (the label's strokes) bridged, at least MIN long.
bands() {
    regions runs "$1" "$2" "$3" "$4" | awk -v n="$5" -v colours="${*:6}" '
        BEGIN {split(colours, c); for (i in c) wanted[c[i]] = 1}
        !($3 in wanted) {next}
        open && $1 - last <= 5 {last = $2; next}
        open && last - first + 1 >= n {print first, last}
        {open = 1; first = $1; last = $2}
        END {if (open && last - first + 1 >= n) print first, last}'
}
headers() { runs column 920 0 999 $header 15 | awk '{print int(($1 + $2) / 2)}'; }
header_y() { headers | sed -n "$(($1 + 1))p"; }
# The frames down column X between headers I and I + 1 (radio buttons, check boxes, combos,
# sliders), as their middles.
frames_below() { runs column "$1" "$(header_y "$2")" "$(header_y $(($2 + 1)))" $frame 8 | awk '{print int(($1 + $2) / 2)}'; }
# The rows of widgets between headers I and I + 1 (or the window's bottom), as their middles: rows
# where some pixel across the panel has a widget's frame colour, or its dot, mark or grab.
widget_rows() {
    local next
    next=$(header_y $(($1 + 1)))
    regions rows 628 "$(header_y "$1")" 990 "${next:-999}" $frame $mark $grab |
        awk '$2 - $1 + 1 >= 8 {print int(($1 + $2) / 2)}'
}
# The first and the last x of a slider's or combo's frame (or its grab) along row Y of the panel.
widget_ends() {
    regions runs row "$1" 620 999 | awk -v f=$frame -v g=$grab '
        $3 != f && $3 != g {next}
        !n {n = 1; first = $1}
        {last = $2}
        END {if (n) print first, last}'
}
# A radio button or check box at X Y is on: its dot or check mark shows.
is_on() { (($(regions count $mark $(($1 - 10)) $(($2 - 10)) $(($1 + 11)) $(($2 + 11))) > 5)); }

# ImGui reads where the pointer is once a frame, so press waits for a frame with the pointer on the
# widget (it shows hovered: the pixel there changes colour) before it clicks, and the pointer stays
# until the caller has seen the click's effect. leave then moves it off the window and waits until
# a pixel of the panel (the pressed one, or X Y COLOUR) shows no hover: the next read is of a frame
# without the pointer.
press() {
    pressed=("$1" "$2" "$(pixel "$1" "$2")")
    xdotool mousemove "$1" "$2"
    wait_for 30 pixel_is_not "${pressed[@]}"
    xdotool click 1
}
leave() {
    xdotool mousemove 1599 999
    if (($#)); then wait_for 30 pixel_is "$@"; else wait_for 30 pixel_is "${pressed[@]}"; fi
}
# Opens or closes the group of header I: what is below it down column 920 (the headers after it,
# or the last group's widgets) changes.
toggle_group() {
    local y before
    y=$(header_y "$1")
    before=$(regions runs column 920 $((y + 15)) 999)
    press 920 "$y"
    wait_for 30 eval '[[ $(regions runs column 920 $((y + 15)) 999) != "$before" ]]'
    leave
}
