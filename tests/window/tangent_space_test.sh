#!/usr/bin/env bash
# Tangent space and normal maps in the real window under Xvfb, with real input through the X
# server and GLFW, all from the panel: the Space radio button "tangent", the Normal map group's
# Map combo (bumps) and its Strength slider, a click that picks a point (its tangent frame's T and
# B arrows appear there), and the classic mistake "normal map without T, B, N" (no change in
# tangent space, where the texel is in that space; a big one in object space). The panel's widgets
# are found on the screen (its group headers, the frames of its radio buttons, check boxes, combo
# and sliders), not at fixed places, so a line added to a group moves no click. Every step waits on
# the window's pixels, for a bounded time; none sleeps.
# Usage: tangent_space_test.sh SHADELAB_EXE WORK_DIR
set -euo pipefail
shadelab=$1 work=$2
rm -rf "$work" && mkdir -p "$work"

export XDG_STATE_HOME=$work/state   # the recent files of this test, not the user's
source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 280 289

source "$(dirname "$0")/panel_widgets.sh"
# The tangent frame's arrows, T (vermillion) and B (ui/theme.cpp).
tangent=d55e00 bitangent=598cff
# The view is the left 620 pixels of the 1000x1000 window, the sphere in its middle (310, 500).
sphere=(250 440 370 560) background=(10 10 60 60)

start_window 90 --size 1000x1000 --set background=1,0,1 --set pick.active=off --set show.tangent_frame=on \
    --save-state "$work/after.state"
wait_for 60 pixel_is 5 5 ff00ff
# The groups open at first: the readout (0), shading and lighting (1), viewer and space (2), model
# (3), normal transform (4). All but the viewer and space close, so the panel has room for it, and
# once the space is chosen it closes too, for the rest: lights (5), mesh (6), normal map (7), camera
# (8), compare (9), overlays (10), mistakes (11).
wait_for 30 eval '(($(headers | wc -l) == 5))'
for group in 0 1 3 4; do toggle_group $group; done

# --- Space: tangent, the fifth radio button of the group's second row (the first is the viewer's)
space_row=$(frames_below 638 2 | sed -n 2p)
[[ -n $space_row ]] || fail "no Space radio buttons in the Viewer and space group"
tangent_x=$(runs row $((space_row - 8)) 620 999 $frame 2 | awk 'NR == 5 {print int(($1 + $2) / 2)}')
[[ -n $tangent_x ]] || fail "the Space row has no fifth radio button"
press "$tangent_x" $((space_row - 8))   # the top of its circle, clear of the dot
wait_for 30 is_on "$tangent_x" "$space_row"
leave
toggle_group 2   # closed again: the panel has room for every group now
save plain "${sphere[@]}"
save empty "${background[@]}"

# --- The Normal map group: its Map combo, then bumps, the item after the chosen one (none) -------
toggle_group 7
read -r combo strength tiling < <(frames_below 700 7 | head -3 | xargs)   # clear of texts and grabs
[[ -n ${tiling:-} ]] || fail "the Normal map group has no combo and two sliders"
press 700 "$combo"
# The popup lists the maps under the combo, the chosen one (none) first and highlighted: the
# first run at least an item high below the combo in neither the panel's nor a frame's colour.
highlighted() { regions runs column 700 $((combo + 12)) 999 | awk -v w=$window_colour -v f=$frame '$2 - $1 >= 15 && $3 != w && $3 != f {print $1, $2; exit}'; }
wait_for 30 eval 'item=$(highlighted); [[ -n $item ]]'
read -r first last <<<"$item"
press 700 $(((first + last) / 2 + last - first + 1))
wait_for 30 differs_more plain 20   # the relief shows on the sphere,
leave 700 "$tiling" $frame          # (the popup gone, over the sliders)
differs_at_most empty 0 || fail "choosing a normal map changed the background"   # and nothing else
save bumps "${sphere[@]}"

# --- Strength (a logarithmic slider): a click at its left end is 0, the plain sphere; at its right end 4
frame_ends=($(runs row "$strength" 620 999 $frame 2 | awk 'NR == 1 {print $1} END {print $2}'))
press $((frame_ends[0] + 2)) "$strength"
wait_for 30 differs_at_most plain 2
leave 700 "$strength" $frame
press $((frame_ends[1] - 2)) "$strength"
wait_for 30 differs_more bumps 5   # more relief than at 1
leave 700 "$strength" $frame
differs_more plain 20 || fail "strength 4 looks like the plain sphere"

# --- A pick: its tangent frame's T and B arrows appear around it --------------------------------
pick_box=(300 320 480 500)
(($(regions like $tangent "${pick_box[@]}") < 5 && $(regions like $bitangent "${pick_box[@]}") < 5)) ||
    fail "T or B colours around the pick before it: the check would prove nothing"
arrows_shown() { (($(regions like $tangent "${pick_box[@]}") > 30 && $(regions like $bitangent "${pick_box[@]}") > 30)); }
xdotool mousemove 390 410 click 1   # the view shows no hover: the pointer stays until the pick shows
wait_for 30 arrows_shown
xdotool mousemove 1599 999

# --- The classic mistake: nothing in tangent space, the sphere's shape gone in object space -------
toggle_group 11
save tangent_space "${sphere[@]}"   # (frames after the pick's: the lens has settled for its arrows)
box=$(frames_below 630 11 | sed -n 5p)   # the fifth of the group's check boxes
[[ -n $box ]] || fail "no check box 'normal map without T, B, N'"
press 630 $((box - 8))
wait_for 30 is_on 638 "$box"
leave
differs_at_most tangent_space 0 || fail "the mistake changed the picture in tangent space"
xdotool key s   # the next space after tangent: object
wait_for 30 differs_more tangent_space 20
save mistaken "${sphere[@]}"
press 630 $((box - 8))
wait_for 30 differs_more mistaken 20
leave
differs_at_most tangent_space 8 || fail "object space with T, B, N does not look like tangent space"

xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $?"
for line in space=object normal_map=bumps normal_map.strength=4 mistake.map_without_tbn=off pick.active=on; do
    grep -qx "$line" "$work/after.state" || fail "the saved state does not say $line"
done
echo "tangent space: chosen in the panel with bumps, strength 0 looked plain and 4 stronger, T and B at the pick, the mistake changed only object space"
