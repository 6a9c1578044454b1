#!/usr/bin/env bash
# lightlab-render as a user runs it: exit codes, one-line errors, reproducing a shot from its PNG, --stats.
# Needs nothing outside the repository; the corpus's files are cli_corpus_test.sh's.
# usage: cli_test.sh LIGHTLAB_RENDER WORK_DIR
set -u
render=$1 work=$2
fixtures=$(cd "$(dirname "$0")/../fixtures" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
source "$(dirname "$0")/cli_lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

check "default scene renders" "$render" -o default.png
check "the PNG exists and is a PNG" bash -c 'head -c 8 default.png | od -An -tx1 | grep -q "89 50 4e 47"'
check "the PNG holds the settings" grep -q "lightlab:settings" default.png
check "re-rendering from the PNG's settings" "$render" --settings default.png -o again.png
check "gives the same file byte for byte" cmp default.png again.png
check "a changed option overrides the settings file" "$render" --settings default.png --ambient 0.5 -o brighter.png
# Pixels, not bytes: the files differ by their settings chunk whether or not the render saw the option.
check "and changes the picture's pixels" python3 "$here/pixels.py" differ default.png brighter.png

"$render" builtin:sphere --stats -o stats.png >stats.json
check "--stats prints the timings as JSON" python3 -c '
import json, sys
d = json.load(open("stats.json"))
for k in ("load_ms", "normals_ms", "upload_ms", "render_ms", "readback_ms", "png_ms"):
    assert isinstance(d[k], (int, float)) and d[k] >= 0, k
assert d["triangles"] > 1000 and d["renderer"], d'

check "--export-gltf writes a model" "$render" builtin:torus --normals face --export-gltf torus.gltf -o t.png
check "that loads again" "$render" torus.gltf -o t2.png
check "--help documents every option the sources add, and a test uses each" \
  python3 "$here/options_from_source.py" "$render" "$here/../.."
check "--version" bash -c "'$render' --version | grep -q lightlab-render"

expect_error 1 "missing.gltf: file not found" missing.gltf -o x.png
expect_error 1 "absolute_uri.gltf: .*absolute" "$fixtures/absolute_uri.gltf" -o x.png
: >empty.glb
expect_error 1 "empty.glb: file is empty" empty.glb -o x.png
echo '{"light": {"direction": [0, 0, 0]}}' >zero.json
expect_error 1 "zero.json" --settings zero.json -o x.png
echo '{"light": ' >broken.json
expect_error 1 "broken.json" --settings broken.json -o x.png
expect_error 2 "light direction" --light-dir 0,0,0 -o x.png
expect_error 2 "--bogus" --bogus
expect_error 2 "--normals" --normals wobbly
expect_error 2 "--size" --size 12 -o x.png
check "no PNG is left behind by a failed run" test ! -e x.png

# Usage is checked before any work: nothing is rendered or written.
expect_error 2 "x.obj" --export-gltf x.obj -o x.png
expect_error 2 "-o" -o ""
expect_error 2 "model" "" -o x.png
check "a refused export wrote no PNG" test ! -e x.png
check "an empty -o wrote no default PNG" test ! -e pyramid.png
printf '{"light": {"ambientIntensity": 0.1, "ambientIntensity": 0.5}}' >dup.json
expect_error 1 "dup.json: light.ambientIntensity: duplicate key" --settings dup.json -o x.png
printf '{"output": {"width": 20000}}' >wide.json
expect_error 1 "wide.json: output size" --settings wide.json -o x.png
printf '{"asset": {"version": "1.0\\n\\u001b[31mforged"}}' >esc.gltf
expect_error 1 'esc.gltf: unsupported glTF version "1.0\\n\\x1b\[31mforged"' esc.gltf -o x.png

# Tiles: a picture drawn in many small tiles equals the one drawn whole (the golden tolerance).
"$render" builtin:torus --size 400x300 --msaa 4 -o whole.png >/dev/null
"$render" builtin:torus --size 400x300 --msaa 4 --tile-pixels 4000 -o tiled.png >/dev/null
check "a tiled render equals the whole one" python3 - <<'PY'
import png
w, h, c, a, _ = png.read("whole.png")
b = png.read("tiled.png").rows
diffs = [max(abs(p - q) for p, q in zip(ra[i:i + c], rb[i:i + c])) for ra, rb in zip(a, b) for i in range(0, w * c, c)]
assert sum(d > 2 for d in diffs) <= 0.005 * w * h and max(diffs) <= 96, (sum(d > 2 for d in diffs), max(diffs))
PY

finish
