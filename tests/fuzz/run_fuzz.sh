#!/usr/bin/env bash
# Builds the libFuzzer target with clang and runs it for a bounded time, seeded from tests/fixtures
# and the shared corpus where present. Prints one PASS/FAIL line; exits 1 on a crash, leaving the
# input in BUILD_DIR/crashes/.
# usage: run_fuzz.sh [BUILD_DIR (build-fuzz)] [SECONDS (60)] [CORPUS_DIR (../shared/corpus)]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build-fuzz} seconds=${2:-60} corpus=${3:-$root/../shared/corpus}

cmake -S "$root/tests/fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang >/dev/null
cmake --build "$build" --target gltf_fuzz

# Seeds: every small model file we have. The working corpus persists between runs in the build folder.
seeds="$build/seeds" work="$build/corpus" crashes="$build/crashes"
rm -rf "$seeds" && mkdir -p "$seeds" "$work" "$crashes"
n=0
for dir in "$root/tests/fixtures" "$corpus/valid" "$corpus/invalid" "$corpus/real"; do
  [ -d "$dir" ] || { echo "fuzz: no seeds from $dir (not found)"; continue; }
  while IFS= read -r -d '' f; do
    n=$((n + 1)) && cp "$f" "$seeds/$n-$(basename "$f")"
  done < <(find "$dir" -type f \( -name '*.gltf' -o -name '*.glb' \) -size -1024k -print0)
done
echo "fuzz: $(ls "$seeds" | wc -l) seed files; running for ${seconds}s"

log="$build/fuzz.log"
set +e
LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0" UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$build/gltf_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=131072 \
  -print_final_stats=1 -dict="$root/tests/fuzz/gltf.dict" -artifact_prefix="$crashes/" "$work" "$seeds" >"$log" 2>&1
rc=$?
set -e
done_line=$(grep -E '^Done [0-9]+ runs' "$log" | tail -1 || true)
cov_line=$(grep -E '#[0-9]+.*cov: ' "$log" | tail -1 | sed -E 's/.*(cov: [0-9]+ ft: [0-9]+).*/\1/' || true)
if [ "$rc" -eq 0 ]; then
  echo "fuzz: PASS ($done_line; $cov_line; corpus $(ls "$work" | wc -l) inputs)"
  exit 0
fi
grep -E 'ERROR|SUMMARY|gltf_fuzz:|Test unit written' "$log" | head -20 >&2 || true
echo "fuzz: FAIL (exit $rc): see $log; the input is in $crashes/" >&2
exit 1
