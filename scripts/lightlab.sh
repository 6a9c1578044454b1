#!/usr/bin/env bash
# LightLab's one entry point on a Debian 12 machine: installs what is missing, builds, then runs.
#   lightlab.sh run   [MODEL]  the editor on MODEL (default: the seed's pyramid); without a display,
#                              renders it headless to lightlab-default.png and says where
#   lightlab.sh test           every test (unit, headless render, GUI under Xvfb, hostile input) through
#                              ctest, then a smoke run of the benchmarks (a few iterations each, their
#                              ratios printed), then every test again under the address and
#                              undefined-behaviour sanitizers, then a 60 s libFuzzer run over the loader
#                              and normals (clang). Each stage fails if it ran nothing.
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

# run_ctest DIR: every test in DIR, then tests/ctest_summary.py's line counting passed, failed, skipped and
# not-run tests apart (CTest's own headline counts a skip as a pass) with the reasons. Fails when a test
# failed or did not run, and when none passed: a tree configured without its tests must not pass.
run_ctest() {
  local status=0 summary=0
  rm -f "$1/ctest.xml"
  ctest --test-dir "$1" --output-on-failure -j2 --no-tests=error --output-junit ctest.xml || status=$?
  python3 tests/ctest_summary.py "$1/ctest.xml" || summary=$?
  if [ "$status" -ne 0 ]; then return "$status"; fi
  return "$summary"
}

# run_fuzz: the libFuzzer run, which must have run inputs: its log's "Done N runs" with N > 0.
run_fuzz() {
  rm -f build-fuzz/fuzz.log
  bash tests/fuzz/run_fuzz.sh build-fuzz 60
  local runs
  runs=$(sed -nE 's/^Done ([0-9]+) runs.*/\1/p' build-fuzz/fuzz.log 2>/dev/null | tail -1)
  if [ -z "$runs" ] || [ "$runs" -eq 0 ]; then
    echo "fuzz: FAIL: no input ran (no \"Done N runs\" with N > 0 in build-fuzz/fuzz.log)" >&2
    return 1
  fi
}

# build [CMAKE ARGS...]: the Release tree in build/.
build() {
  setup
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_WERROR=ON "$@" >/dev/null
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
    # The tests explicitly: a tree configured with LIGHTLAB_BUILD_TESTS=OFF keeps it in its cache.
    build -DLIGHTLAB_BUILD_TESTS=ON
    run_ctest build
    # The benchmarks behind docs/performance.md, a few iterations each: that they run, and their ratios.
    python3 tests/bench/bench_smoke.py build
    # Every test again under AddressSanitizer + UndefinedBehaviorSanitizer, the editor's GUI tests (the
    # monkey among them) included: one build tree, so the library is compiled once more, not twice.
    cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLIGHTLAB_SANITIZE=ON \
      -DLIGHTLAB_BUILD_EDITOR=ON -DLIGHTLAB_WERROR=ON -DLIGHTLAB_BUILD_TESTS=ON >/dev/null
    cmake --build build-sanitize
    LSAN_OPTIONS="suppressions=$(pwd)/tests/sanitizer/lsan.supp:print_suppressions=0" \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      run_ctest build-sanitize
    # Loading, validation and normals under libFuzzer; a crash fails the run and keeps its input.
    run_fuzz
    ;;
  *)
    echo "usage: $0 run [MODEL] | test | build" >&2
    exit 2
    ;;
esac
