#!/usr/bin/env bash
# lightlab-render on the shared corpus's invalid files: exit 1 and one line naming the file and the reason.
# Exits 77 (CTest's SKIP_RETURN_CODE) naming the folder where the corpus is missing.
# usage: cli_corpus_test.sh LIGHTLAB_RENDER CORPUS_DIR WORK_DIR
set -u
render=$1 corpus=$2 work=$3
if [ ! -d "$corpus/invalid" ]; then
  echo "SKIPPED: corpus folder $corpus/invalid not found (set LIGHTLAB_CORPUS_DIR)"
  exit 77
fi
source "$(dirname "$0")/cli_lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

# A missing file is an error naming the file too: check that each one exists, so the reason is the file's.
for f in node__node_loop.gltf glb__empty_file.glb glb__invalid_magic.glb; do
  check "$f is in the corpus" test -f "$corpus/invalid/$f"
done
expect_error 1 "node__node_loop.gltf: .*node loop" "$corpus/invalid/node__node_loop.gltf" -o x.png
expect_error 1 "glb__empty_file.glb: file is empty" "$corpus/invalid/glb__empty_file.glb" -o x.png
expect_error 1 "glb__invalid_magic.glb: .*magic" "$corpus/invalid/glb__invalid_magic.glb" -o x.png
check "no PNG is left behind by a failed run" test ! -e x.png
finish
