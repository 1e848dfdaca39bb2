#!/usr/bin/env bash
# The panel's Files group in the real window under Xvfb, with real input through the X server and
# GLFW: a state file's name typed in its field and saved with "Save state"; the state changed (key
# 1) and the file opened again with "Open state", then changed again and opened from the Recent
# list: each time the view is the saved one again, pixel for pixel. Then, with a lesson open (its
# pane hidden with L), "Copy this view as a lesson step" puts a step on the clipboard (read with
# read_clipboard.py) and "Append this view to the lesson" adds one to the lesson: each, at the end
# of a lesson, passes check-lesson and renders as the view was (the saved state, with Blinn-Phong).
# The widgets are found on the screen (panel_widgets.sh). Every step waits on the window's pixels or
# the files, for a bounded time; none sleeps.
# Usage: files_test.sh SHADELAB_EXE COMPARE_IMAGES_EXE WORK_DIR
set -euo pipefail
shadelab=$1 compare_images=$2 work=$3
rm -rf "$work" && mkdir -p "$work/home"

# The recent files, progress and pictures of this test, not the user's.
export HOME=$work/home XDG_STATE_HOME=$work/state XDG_DATA_HOME=$work/data XDG_CONFIG_HOME=$work/config
source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 290 299
source "$(dirname "$0")/panel_widgets.sh"
# The view is the left 620 pixels of the 1000x1000 window, the sphere in its middle (below the
# caption a key shows at its top). The Files group's buttons are drawn in the button colour and
# labelled in white.
sphere=(70 250 570 750) button=284472 text=ffffff
lesson=$work/lesson/mine.toml saved=$work/saved.state
mkdir -p "$work/lesson"
"$shadelab" new-lesson "$lesson" >/dev/null
cp "$lesson" "$work/lesson/copied.toml"   # the clipboard's step goes at the end of this one

start_window 90 --size 1000x1000 --set background=1,0,1 --lesson "$lesson"
xdotool key l   # the lesson pane hidden: the view takes the window's left part
wait_for 60 pixel_is 5 5 ff00ff
# The groups open at first (0 to 4, the five headers in sight) close; Files, the last (13), opens.
wait_for 30 eval '(($(headers | wc -l) == 5))'
for group in 0 1 2 3 4; do toggle_group $group; done
(($(headers | wc -l) == 14)) || fail "not 14 group headers in the panel"
toggle_group 13
files_y=$(header_y 13)

# The Files group's buttons down column 650 (their left edges): Save state (Open state beside it,
# the second along a row above their labels), Copy this view, Append this view; and the lines of
# white text between Y0 and Y1, as middles.
buttons() { bands column 650 "$files_y" 999 8 $button | awk '{print int(($1 + $2) / 2)}'; }
text_lines() {
    regions rows 628 "$1" 990 "$2" $text |
        awk 'n && $1 - last > 4 {print int((first + last) / 2); n = 0}
             !n {n = 1; first = $1} {last = $2} END {if (n) print int((first + last) / 2)}'
}

# --- Save: the file's name typed into the field (found at its right end, clear of its hint) -----
field=$(runs column 985 "$files_y" 999 $frame 8 | awk 'NR == 1 {print int(($1 + $2) / 2)}')
[[ -n $field ]] || fail "no file name field in the Files group"
# A text field shows no hover, so the click goes with the move (ImGui takes them in separate frames);
# the name typed shows in white where the hint was grey: many light pixels, more than the text
# cursor's alone.
xdotool mousemove 985 "$field" click 1
xdotool type "$saved"
wait_for 30 eval '(($(regions bright 176 628 $((field - 8)) 990 $((field + 8))) > 80))'
xdotool mousemove 1599 999
wait_for 30 eval '(($(buttons | wc -l) == 3))'   # Save and Open are enabled now that there is a name
save_y=$(buttons | head -1)
open_x=$(bands row $((save_y - 7)) 628 999 8 $button | awk 'NR == 2 {print $1 + 5}')
[[ -n $open_x ]] || fail "no Open state button beside Save state"
press 660 "$save_y"
wait_for 30 test -s "$saved"
leave
save saved_view "${sphere[@]}"

# --- Open: flat shading (key 1) changes the view, "Open state" brings the saved one back ---------
xdotool key 1
wait_for 30 differs_more saved_view 10
press "$open_x" "$save_y"
wait_for 30 differs_at_most saved_view 0
leave

# --- Recent: the saved file is listed under "Recent" (its second line of text); a click opens it -
xdotool key 1
wait_for 30 differs_more saved_view 10
read -r copy_y append_y < <(buttons | sed -n '2,3p' | xargs)
recent_y=$(text_lines $((save_y + 12)) $((copy_y - 12)) | sed -n 2p)
[[ -n $recent_y ]] || fail "no recent file listed under Save state"
press 700 "$recent_y"
wait_for 30 differs_at_most saved_view 0
leave

# --- Copy this view as a lesson step, Append this view to the lesson: Blinn-Phong (key B) first --
xdotool key b
wait_for 30 differs_more saved_view 10
press 660 "$copy_y"
copied() { python3 "$(dirname "$0")/read_clipboard.py" >"$work/clipboard.toml" && grep -q '^\[\[step\]\]' "$work/clipboard.toml"; }
wait_for 30 copied
leave
press 660 "$append_y"
wait_for 30 eval '(($(grep -c "^\[\[step\]\]" "$lesson") == 2))'
xdotool mousemove 1599 999   # (no more clicks: the window quits)
xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $?"

"$shadelab" render --state "$saved" --size 320x240 --out "$work/saved.png" || fail "render does not accept the saved state"
# The view copied and appended was the saved state with Blinn-Phong (key B): each step renders so.
printf '\n' >>"$work/lesson/copied.toml"
cat "$work/clipboard.toml" >>"$work/lesson/copied.toml"
"$shadelab" render --state "$saved" --set lighting=blinn-phong --size 320x240 --out "$work/view.png"
for file in "$lesson" "$work/lesson/copied.toml"; do
    "$shadelab" check-lesson "$file" || fail "$file with the view's step does not check"
    grep -qx 'lighting = "blinn-phong"' "$file" || fail "the view's step in $file does not say lighting = \"blinn-phong\""
    "$shadelab" render --lesson "$file" --step 2 --size 320x240 --out "$work/step2.png"
    "$compare_images" "$work/view.png" "$work/step2.png" "$work/step2-diff.png" ||
        fail "the view's step in $file does not render as the window's view (diff: $work/step2-diff.png)"
done
echo "files: saved from the panel, opened again with Open state and from Recent (the saved view each time), the copied and the appended lesson steps check and render as the view was"
