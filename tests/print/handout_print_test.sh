#!/usr/bin/env bash
# A handout in a real browser: Debian's chromium, headless, prints one lesson's handout to PDF on
# A4 and on Letter, and takes a screenshot of it. The PDF must have the paper's size, several steps
# to a page (the steps fill at most ceil(steps / 2) pages before the answer key, so no step has a
# half-empty page of its own), text on every page, every picture whole on one page (poppler lists
# an image once per page it is drawn on: a picture split across two pages would be listed twice),
# and the hints only in the answer key. The pages as PNGs stay in WORK_DIR, to look at.
# Usage: handout_print_test.sh SHADELAB_EXE LESSON.toml WORK_DIR
set -euo pipefail
shadelab=$1 lesson=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

name=$(basename "$lesson" .toml)
steps=$(grep -c '^\[\[step\]\]' "$lesson")
most_step_pages=$(((steps + 1) / 2))

# chromium FLAGS...: headless, with its profile in WORK_DIR (no HOME needed), printing no header
# or footer of its own.
chromium_run() {
    chromium --headless --no-sandbox --disable-gpu --user-data-dir="$work/profile" --no-first-run \
        --no-pdf-header-footer "$@" >>"$work/chromium.log" 2>&1 || fail "chromium failed (see $work/chromium.log)"
}

# check_pdf PAPER WIDTH HEIGHT: the handout for PAPER, printed, has the size WIDTH x HEIGHT points.
check_pdf() {
    local paper=$1 width=$2 height=$3 dir=$work/$1
    "$shadelab" handout "$lesson" --paper "$paper" --out "$dir" >/dev/null
    local html=$dir/$name.html pdf=$dir/$name.pdf
    chromium_run --print-to-pdf="$pdf" "file://$html"
    [[ -s $pdf ]] || fail "$paper: chromium wrote no PDF"

    local pages size
    pages=$(pdfinfo "$pdf" | awk '/^Pages:/ {print $2}')
    size=$(pdfinfo "$pdf" | sed -n 's/^Page size: *\([0-9.]*\) x \([0-9.]*\) pts.*/\1 \2/p')
    read -r w h <<<"$size"
    awk -v w="$w" -v h="$h" -v W="$width" -v H="$height" 'BEGIN { exit !((w - W)^2 < 1 && (h - H)^2 < 1) }' ||
        fail "$paper: the pages are $w x $h points, not $width x $height"

    # (Each text is kept whole before it is searched: grep -q stopping early would fail the pipe.)
    local key_page=0 page text
    for ((page = 1; page <= pages; ++page)); do
        text=$(pdftotext -f "$page" -l "$page" "$pdf" -)
        [[ -n ${text//[[:space:]]/} ]] || fail "$paper: page $page of $pages is empty"
        if ((key_page == 0)) && grep -qx 'Answer key' <<<"$text"; then key_page=$page; fi
    done
    ((key_page > 0)) || fail "$paper: no page starts the answer key"
    (((key_page - 1) <= most_step_pages)) ||
        fail "$paper: the $steps steps take $((key_page - 1)) pages; several to a page would take at most $most_step_pages"

    local images
    images=$(pdfimages -list "$pdf" | awk 'NR > 2 && $3 == "image"' | wc -l)
    ((images == steps)) || fail "$paper: $images pictures drawn for $steps steps (a picture split across pages?)"

    local steps_text key_text
    steps_text=$(pdftotext -l $((key_page - 1)) "$pdf" -)
    key_text=$(pdftotext -f "$key_page" "$pdf" -)
    if grep -q '^Hint:' <<<"$steps_text"; then fail "$paper: a hint before the answer key"; fi
    grep -q '^Hint:' <<<"$key_text" || fail "$paper: no hint in the answer key"

    pdftoppm -png -r 50 "$pdf" "$dir/page"
    echo "$paper: $steps steps on $((key_page - 1)) pages, the answer key on $((pages - key_page + 1)); $dir/page-*.png"
}

check_pdf a4 595.276 841.89
check_pdf letter 612 792

# The handout on a screen, as a reader opens it.
chromium_run --screenshot="$work/screen.png" --window-size=1280,2000 "file://$work/a4/$name.html"
[[ -s $work/screen.png ]] || fail "chromium took no screenshot"
echo "screenshot: $work/screen.png"
