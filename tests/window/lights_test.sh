#!/usr/bin/env bash
# Several lights in the real window under Xvfb, with real input through the X server and GLFW, all
# from the panel's Light and material group: its Lights slider makes a second light shine (the
# picture changes), a click picks a point (n, l, v, r, h there, the readout at the top of the
# panel), the selection buttons choose light 2 (the l, r, h arrows at the pick and the readout's
# numbers change, the lit picture does not), and light 2 put on the camera changes the picture.
# The widgets are found on the screen (panel_widgets.sh), not at fixed places. Every step waits on
# the window's pixels, for a bounded time; none sleeps.
# Usage: lights_test.sh SHADELAB_EXE WORK_DIR
set -euo pipefail
shadelab=$1 work=$2
rm -rf "$work" && mkdir -p "$work"

export XDG_STATE_HOME=$work/state   # the recent files of this test, not the user's
source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 290 299
source "$(dirname "$0")/panel_widgets.sh"
# The view is the left 620 pixels of the 1000x1000 window; the pick at (300, 420), its arrows
# around it: light 1 (up and to the right of the sphere) has its l arrow up to the right of the
# pick, light 2 (to the left) to its left. The readout is pinned at the top of the panel: its top
# lines name the selected light ("light 1 of 2") and give n and that light's l.
sphere=(70 250 570 750) gizmos=(150 200 470 560) readout=(628 50 990 145)
l_colour=f0e442 right_of_pick=(310 200 480 415) left_of_pick=(60 300 295 415)
l_arrow_towards() {  # right|left: yellow (l's arrow, its label) there and not on the other side
    local towards=("${right_of_pick[@]}") away=("${left_of_pick[@]}")
    [[ $1 == right ]] || { towards=("${left_of_pick[@]}") away=("${right_of_pick[@]}"); }
    (($(regions like $l_colour "${towards[@]}") > 30 && $(regions like $l_colour "${away[@]}") < 5))
}

start_window 90 --size 1000x1000 --set background=1,0,1 --set pick.active=off \
    --save-state "$work/after.state"
wait_for 60 pixel_is 5 5 ff00ff
# The groups open at first: the readout (0), shading and lighting (1), viewer and space (2), model
# (3), normal transform (4). The readout stays; the others close, and Light and material (5) opens.
wait_for 30 eval '(($(headers | wc -l) == 5))'
for group in 1 2 3 4; do toggle_group $group; done
toggle_group 5
save one_light "${sphere[@]}"

# --- Lights: 2, a click at 0.4 of the slider (1 at its left end, 4 at its right) -----------------
# The group's rows of widgets: the slider, the selection (once there are two), the type, where the
# light is, its position, its colour, ...
lights_y=$(widget_rows 5 | head -1)
read -r slider_left slider_right < <(widget_ends "$lights_y")
[[ -n ${slider_right:-} ]] || fail "no Lights slider in the Light and material group"
press $((slider_left + (slider_right - slider_left) * 2 / 5)) "$lights_y"
wait_for 30 differs_more one_light 10   # the second light shines
leave $((slider_right - 2)) "$lights_y" $frame   # (the slider's right end, clear of the grab)

# --- A pick: the arrows at it, the readout of the selected light (light 1) -----------------------
save unpicked "${gizmos[@]}"
xdotool mousemove 300 420 click 1   # the view shows no hover: the pointer stays until the pick shows
wait_for 30 differs_more unpicked 40
xdotool mousemove 1599 999
save two_lights "${sphere[@]}"   # with the arrows: the lit picture is compared away from them below
l_arrow_towards right || fail "light 1's l arrow is not up to the right of the pick"
save light1_readout "${readout[@]}"
save light1_shading 400 600 560 740   # a part of the sphere clear of the arrows and their labels

# --- The selection: light 2, the second radio button of the row under the slider ---------------
selected_row=$(widget_rows 5 | sed -n 2p)
read -r first_x second_x < <(runs row $((selected_row - 8)) 620 999 $frame 2 | awk '{printf "%d ", ($1 + $2) / 2} END {print ""}')
[[ -n ${second_x:-} ]] || fail "no buttons to select the light under the Lights slider"
is_on "$first_x" "$selected_row" || fail "light 1 is not the selected one at first"
press "$second_x" $((selected_row - 8))   # the top of its circle, clear of the dot
wait_for 30 is_on "$second_x" "$selected_row"
leave
wait_for 30 l_arrow_towards left             # l (and r, h) now light 2's
wait_for 30 differs_more light1_readout 40   # and so are the readout's light and its l
differs_at_most light1_shading 0 || fail "selecting a light changed the lit picture"

# --- Light 2 on the camera: the third radio button of its "Light on" row ------------------------
attach_row=$(widget_rows 5 | sed -n 4p)
camera_x=$(runs row $((attach_row - 8)) 620 999 $frame 2 | awk 'NR == 3 {print int(($1 + $2) / 2)}')
[[ -n $camera_x ]] || fail "no third button (camera) in the Light on row"
press "$camera_x" $((attach_row - 8))
wait_for 30 is_on "$camera_x" "$attach_row"
leave
wait_for 30 differs_more light1_shading 10   # light 2 moved with the camera: the sphere looks other

xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $?"
for line in lights=2 light.selected=2 light1.attach=world light2.attach=camera pick.active=on; do
    grep -qx "$line" "$work/after.state" || fail "the saved state does not say $line"
done
echo "lights: a second light from the slider changed the picture, selecting it moved l, r, h and the readout (not the lit picture), putting it on the camera changed the picture"
