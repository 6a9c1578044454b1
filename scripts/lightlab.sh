#!/usr/bin/env bash
# LightLab's one entry point on a Debian 12 machine: installs what is missing, builds, then runs.
#   lightlab.sh run   [MODEL]  the editor on MODEL (default: the seed's pyramid); without a display,
#                              renders it headless to lightlab-default.png and says where
#   lightlab.sh test           every test (unit, headless render, GUI under Xvfb, hostile input) through
#                              ctest, then all of them again under the address and undefined-behaviour
#                              sanitizers, then a 60 s libFuzzer run over the loader and normals (clang)
#   lightlab.sh build          set up and build only
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config git
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libpng-dev libjpeg62-turbo-dev libcli11-dev
  libosmesa6-dev libglfw3-dev libimgui-dev libgl1-mesa-dri
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  xvfb xauth xdotool imagemagick x11-utils python3
  # The export test's glTF clients. npm only where it is missing: a Node.js that bundles it (NodeSource's)
  # conflicts with Debian's npm package.
  nodejs $(command -v npm > /dev/null || echo npm))

setup() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "lightlab: installing ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
}

# run_ctest DIR: every test in DIR, then a line that counts skipped tests apart from passed ones (CTest's
# own headline does not) and says why they skipped.
run_ctest() {
  local status=0
  ctest --test-dir "$1" --output-on-failure -j2 --output-junit ctest.xml || status=$?
  python3 tests/ctest_summary.py "$1/ctest.xml"
  return "$status"
}

build() {
  setup
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_WERROR=ON >/dev/null
  cmake --build build
}

case "${1:-run}" in
  build) build ;;
  run)
    build
    model="${2:-builtin:pyramid}"
    if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
      exec build/app/lightlab "$model"
    fi
    echo "lightlab: no display; rendering $model headless instead of opening the editor"
    build/app/lightlab-render "$model" -o lightlab-default.png
    echo "lightlab: the picture is $(pwd)/lightlab-default.png"
    ;;
  test)
    build
    run_ctest build
    # Every test again under AddressSanitizer + UndefinedBehaviorSanitizer, the editor's GUI tests (the
    # monkey among them) included: one build tree, so the library is compiled once more, not twice.
    cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLIGHTLAB_SANITIZE=ON \
      -DLIGHTLAB_BUILD_EDITOR=ON -DLIGHTLAB_WERROR=ON >/dev/null
    cmake --build build-sanitize
    LSAN_OPTIONS="suppressions=$(pwd)/tests/sanitizer/lsan.supp:print_suppressions=0" \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      run_ctest build-sanitize
    # Loading, validation and normals under libFuzzer; a crash fails the run and keeps its input.
    bash tests/fuzz/run_fuzz.sh build-fuzz 60
    ;;
  *)
    echo "usage: $0 run [MODEL] | test | build" >&2
    exit 2
    ;;
esac
