#!/usr/bin/env bash
# lightlab-render --sweep FROM:TO:N as a user runs it: the numbered frames and the sheet, their sizes,
# each frame's own light in its settings chunk, and one-line usage errors (exit 2, nothing written).
# usage: sweep_cli_test.sh LIGHTLAB_RENDER WORK_DIR
set -u
render=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$(dirname "$0")/cli_lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

check "a 5-frame sweep renders" "$render" builtin:sphere:500 --sweep -90:90:5 --size 200x100 -o arc.png
check "the sweep rasterises once (its first frame) and relights the other four" bash -c \
  "'$render' builtin:sphere:500 --sweep -90:90:5 --size 200x100 -o stats.png --stats | grep -q '\"rasterizations\": 1, \"relight_passes\": 4,'"
rm -f stats_*.png
check "frames arc_000 .. arc_004 and the sheet, nothing else" bash -c \
  '[ "$(ls | grep "^arc" | sort | tr "\n" " ")" = "arc_000.png arc_001.png arc_002.png arc_003.png arc_004.png arc_sheet.png " ]'
check "frames are the output size, the sheet 3x2 cells of 200x100 thumbnails" python3 -c '
from png import size
assert size("arc_003.png") == (200, 100), size("arc_003.png")
gap = 4
assert size("arc_sheet.png") == (gap + 3 * (200 + gap), gap + 2 * (100 + 14 + gap)), size("arc_sheet.png")'
# A frame of the sweep is relit; re-rendered from its own settings chunk it is drawn in full, which the
# relight pass equals within 1/255 (tests/relight_gl_test.cpp checks that on every golden scene too).
cat > within_1.py <<'PY'
import sys
import png
a, b = (png.read(p) for p in sys.argv[1:3])
assert a[:3] == b[:3], (a[:3], b[:3])
worst = max(abs(x - y) for ra, rb in zip(a.rows, b.rows) for x, y in zip(ra, rb))
assert worst <= 1, "a channel differs by %d/255" % worst
PY
check "the first frame reproduces from its own settings (within 1/255)" bash -c \
  "'$render' builtin:sphere:500 --settings arc_000.png -o again.png && python3 within_1.py arc_000.png again.png"
check "the last frame reproduces from its own settings (within 1/255)" bash -c \
  "'$render' builtin:sphere:500 --settings arc_004.png -o again4.png && python3 within_1.py arc_004.png again4.png"
# Pixels, not bytes: each frame's settings chunk differs even where its light did not reach the render.
# Beyond 1/255: a relit frame equals a full draw of the same light only within that.
check "the middle and the ends differ in their pixels, by more than 1/255" bash -c \
  "python3 '$here/pixels.py' differ arc_000.png arc_002.png 1 && python3 '$here/pixels.py' differ arc_000.png arc_004.png 1"
check "N = 1 gives one frame" "$render" builtin:cube --sweep 30:60:1 --size 64x64 -o one.png
check "one.png itself is not written" bash -c '[ -f one_000.png ] && [ -f one_sheet.png ] && [ ! -e one_001.png ] && [ ! -e one.png ]'

for bad in "1:2" "a:2:3" "1:2:0" "1:2:-1" "1:2:2.5" "1:nan:3" "1:2:3:4" "1:2:100000" ""; do
  expect_error 2 "--sweep" builtin:cube --sweep "$bad" -o bad.png
done
check "no file from the refused sweeps" bash -c '! ls bad* 2>/dev/null | grep -q .'
finish
