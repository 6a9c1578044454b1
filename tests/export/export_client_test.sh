#!/usr/bin/env bash
# Reads lightlab-render's glTF export back with real glTF clients: three.js's GLTFLoader in Node checks the
# light's type, direction, colour and intensity (and LightLab's extras), and the Khronos glTF-Validator
# must report 0 errors and 0 warnings. The npm packages are installed once into CACHE (in the build tree).
# Node.js and npm are part of the set-up (scripts/lightlab.sh installs them) and the npm registry is
# reachable wherever the tests run, so a missing tool or a failed install fails the test: it never skips.
# Usage: export_client_test.sh LIGHTLAB_RENDER WORK_DIR CACHE_DIR
set -euo pipefail
render=$1 work=$2 cache=$3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work" "$cache"

# Pinned, so the test reads the same client code every run.
packages=(three@0.170.0 gltf-validator@2.0.0-dev.3.10)
if [[ ! -f "$cache/node_modules/three/package.json" || ! -f "$cache/node_modules/gltf-validator/package.json" ]]; then
  if ! command -v npm > /dev/null || ! command -v node > /dev/null; then
    echo "FAIL: node and npm are not installed (scripts/lightlab.sh build installs them)"
    exit 1
  fi
  if ! timeout 300 npm install --prefix "$cache" --no-audit --no-fund --loglevel=error --fetch-retries=1 \
      --fetch-timeout=30000 "${packages[@]}" \
      > "$work/npm.log" 2>&1; then
    echo "FAIL: npm could not install ${packages[*]}: $(grep -m 1 "npm error" "$work/npm.log" || tail -n 1 "$work/npm.log")"
    exit 1
  fi
fi

# A light that is neither an axis nor white, and a diffuse intensity that is not the default.
if ! command -v node > /dev/null; then
  echo "FAIL: node is not installed (scripts/lightlab.sh build installs it)"
  exit 1
fi
for ext in glb gltf; do
  "$render" builtin:cube -o "$work/cube.png" --size 64x48 --light-dir 0.3,-0.5,-0.8 \
    --light-color 1,0.5,0.25 --diffuse 0.6 --ambient 0.2 --export-gltf "$work/cube.$ext" > /dev/null
  NODE_PATH="$cache/node_modules" node "$here/read_export.mjs" "$cache/node_modules" "$work/cube.$ext" \
    0.3,-0.5,-0.8 1,0.5,0.25 0.6 0.2
done
