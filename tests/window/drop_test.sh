#!/usr/bin/env bash
# Files dropped on the real window under Xvfb, through the X server's drag and drop protocol (XDND,
# sent by xdnd_drop.py as a file manager would) and GLFW: a state file with a bad line is refused
# (the caption says so, the picture stays, the window lives on); an OBJ model becomes the mesh (the
# picture and the Mesh group change); a malformed one is explained in the Mesh group; a lesson
# opens in the lesson pane. Every step waits on the
# window's pixels, for a bounded time; none sleeps.
# Usage: drop_test.sh SHADELAB_EXE OBJ_FILE LESSON_FILE WORK_DIR
set -euo pipefail
shadelab=$1 obj=$2 lesson=$3 work=$4
rm -rf "$work" && mkdir -p "$work"

# The recent files and the lesson's progress of this test, not the user's.
export XDG_STATE_HOME=$work/state XDG_DATA_HOME=$work/data
source "$(dirname "$0")/screen_test_helpers.sh"
open_screen 290 299
source "$(dirname "$0")/panel_widgets.sh"
drop() { python3 "$(dirname "$0")/xdnd_drop.py" "$window" 310 500 "$1" || fail "the window did not take the drop of $1"; }
# The view is the left 620 pixels of the 1000x1000 window: the sphere in its middle, the caption
# at its top.
sphere=(70 250 570 750) caption=(0 0 620 80)

start_window 90 --size 1000x1000 --set background=1,0,1 --set pick.active=off
wait_for 60 pixel_is 5 5 ff00ff
# The groups open at first (0 to 4) close; Mesh (6) opens.
wait_for 30 eval '(($(headers | wc -l) == 5))'
for group in 0 1 2 3 4; do toggle_group $group; done
toggle_group 6
mesh_group=(628 "$(header_y 6)" 990 999)   # (down to the window's bottom: its lines grow)
save sphere "${sphere[@]}"
save caption "${caption[@]}"
save mesh_group "${mesh_group[@]}"

# --- A state file with a bad line: refused, said in the caption; the picture stays ---------------
printf 'shading=phong\nno.such.key=1\n' >"$work/bad.state"
drop "$work/bad.state"
wait_for 30 differs_more caption 40
differs_at_most sphere 0 || fail "the refused state file changed the picture"
kill -0 $app 2>/dev/null || fail "the window is gone after the drop of a bad file"

# --- An OBJ model: the mesh, in the picture and in the Mesh group --------------------------------
drop "$obj"
wait_for 30 differs_more sphere 40
wait_for 30 differs_more mesh_group 40

# --- A malformed OBJ: the Mesh group says why it cannot be used; the window lives on -------------
save cube "${sphere[@]}"
save cube_group "${mesh_group[@]}"
printf 'v 0 0 0\nv 1 0\nf 1 2 3\n' >"$work/bad.obj"
drop "$work/bad.obj"
wait_for 30 differs_more cube_group 40
kill -0 $app 2>/dev/null || fail "the window is gone after the drop of a malformed OBJ"

# --- A lesson: its pane opens at the window's left edge, where the view was ----------------------
drop "$lesson"
wait_for 30 pixel_is_not 5 5 ff00ff

xdotool windowfocus --sync "$window" key --clearmodifiers ctrl+q
wait $app || fail "shadelab exited with status $?"
echo "drop: a bad state file was refused with a caption, an OBJ became the mesh, a lesson opened in its pane, all dropped through XDND"
