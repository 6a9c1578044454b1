#!/usr/bin/env python3
"""The benchmarks' smoke run: each benchmark behind a figure of docs/performance.md, a few iterations
(LIGHTLAB_BENCH_SMOKE=1, see bench_util.hpp), to show that they still build, run and report, and what
their ratios come to on this machine now.

A smoke run measures nothing to a figure's precision (three iterations on a shared machine), so it fails
only on what no noise explains: a program that fails or is missing, a benchmark that reports an error or
did not run, a ratio that is not a positive number, and the floors below, each an order of magnitude
under its expected value (work 200 or 1000 times larger must cost more than 20 or 10 times as much).

usage: bench_smoke.py BUILD_DIR     (the Release build: BUILD_DIR/tests/bench/*)
Ends with "benchmarks: N passed, N failed"; exits 1 if any failed or none ran.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

# (program, filter, the benchmarks that must have run: each a name that some run's name starts with)
RUNS = [
    ("normals_bench", "BM_RatioToSeed|BM_ThreadSpeedup", ["BM_RatioToSeed/", "BM_ThreadSpeedup/"]),
    ("render_gl_bench",
     "BM_RendererDraw/100000|BM_RendererDrawMsaa4|BM_FullScreenFloor|BM_RelightVsFullRedraw|"
     "BM_OrbitRelitVsDirect|BM_FirstDraw|BM_FaceVertexSwitch|BM_VariantVsBranchingShader",
     ["BM_RendererDraw/100000", "BM_RendererDrawMsaa4/100000", "BM_RelightVsFullRedraw/",
      "BM_OrbitRelitVsDirect/", "BM_FirstDraw/", "BM_FaceVertexSwitch/", "BM_VariantVsBranchingShader/"]),
    ("process_bench", "BM_ProcessVsFloor|BM_LoadThreads|BM_LoadCancel|BM_AmbientVsFullEquation",
     ["BM_ProcessVsFloor/", "BM_LoadThreads/", "BM_LoadCancel/", "BM_AmbientVsFullEquation/"]),
    ("png_bench", "^BM_PngEncode/(libpng/1|stb/8)$", ["BM_PngEncode/libpng/1", "BM_PngEncode/stb/8"]),
    ("accuracy_gl_bench", ".", ["BM_AccuracyMsaaCost", "BM_AccuracyCostGrowsWithWork",
                                "BM_AccuracyRepeatSpread"]),
]

# The counters printed: those that are ratios, and the repeat check's row counts.
RATIO = re.compile(r"_over_|_ratio$|^speedup|^speed_vs_|^of_ceiling$|_x\d+_|^rows")
# Counters that may be 0 (counts, not ratios).
COUNTS = {"rows", "rows_apart"}

# Ratios of two benchmarks' times in the same run: (label, numerator, denominator).
DERIVED = [
    ("4x MSAA frame / 1x frame, 100k", "BM_RendererDrawMsaa4/100000", "BM_RendererDraw/100000"),
    ("stb_image_write / libpng level 1", "BM_PngEncode/stb/8", "BM_PngEncode/libpng/1"),
]

# (benchmark name prefix, counter, the least it may be): far below any value the work allows.
FLOORS = [
    ("BM_AccuracyCostGrowsWithWork", "uniform_x1000_triangles", 10.0),
    ("BM_AccuracyCostGrowsWithWork", "angle_x1000_triangles", 10.0),
    ("BM_AccuracyCostGrowsWithWork", "inverse_transpose_x200_instances", 20.0),
    ("BM_AccuracyCostGrowsWithWork", "world_x200_instances", 20.0),
]

SUFFIX = re.compile(r"(/iterations:\d+|/manual_time|/real_time|/min_time:[0-9.]+)+$")


def short(name):
    return SUFFIX.sub("", name)


def run_program(path, bench_filter, out):
    env = dict(os.environ, LIGHTLAB_BENCH_SMOKE="1")
    cmd = [path, f"--benchmark_filter={bench_filter}", "--benchmark_min_time=0.01",
           f"--benchmark_out={out}", "--benchmark_out_format=json"]
    proc = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return proc.returncode, proc.stderr


def check_program(bench_dir, program, bench_filter, expected, results, failures):
    path = os.path.join(bench_dir, program)
    if not os.access(path, os.X_OK):
        failures.append(f"{program}: not built ({path} missing)")
        return
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        start = time.monotonic()
        rc, stderr = run_program(path, bench_filter, out.name)
        seconds = time.monotonic() - start
        try:
            with open(out.name) as f:
                report = json.load(f)
        except (OSError, ValueError):
            report = {}
    runs = report.get("benchmarks", [])
    load = report.get("context", {}).get("load_avg", [])
    load_text = f", load average {load[0]:.1f}" if load else ""
    print(f"{program}: {len(runs)} benchmarks in {seconds:.1f} s{load_text}")
    if rc != 0:
        tail = " | ".join(stderr.strip().splitlines()[-3:])
        failures.append(f"{program}: exit {rc}: {tail}")
    for run in runs:
        name = short(run["name"])
        results[name] = run
        if run.get("error_occurred"):
            failures.append(f"{name}: {run.get('error_message', 'error')}")
            continue
        shown = []
        for key, value in sorted(run.items()):
            if not isinstance(value, (int, float)) or not RATIO.search(key):
                continue
            shown.append(f"{key}={value:.3g}")
            if not math.isfinite(value) or (value <= 0 and key not in COUNTS):
                failures.append(f"{name}: {key} is {value}, not a positive ratio")
        print(f"  {name:<46} {' '.join(shown) if shown else '%.3g %s' % (run['real_time'], run['time_unit'])}")
    for prefix in expected:
        if not any(name.startswith(prefix) for name in results):
            failures.append(f"{program}: {prefix} did not run (renamed, or the filter misses it)")


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    bench_dir = os.path.join(sys.argv[1], "tests", "bench")
    results, failures = {}, []
    start = time.monotonic()
    for program, bench_filter, expected in RUNS:
        check_program(bench_dir, program, bench_filter, expected, results, failures)
    for label, num, den in DERIVED:
        if num in results and den in results and results[den]["real_time"] > 0:
            print(f"  {label}: {results[num]['real_time'] / results[den]['real_time']:.3g}")
    for prefix, counter, least in FLOORS:
        for name, run in results.items():
            if name.startswith(prefix) and counter in run and not run[counter] > least:
                failures.append(f"{name}: {counter} = {run[counter]:.3g}, not above {least:g}")
    bad = {f.split(":")[0] for f in failures}
    passed = sum(1 for name in results if name not in bad)
    for f in failures:
        print(f"FAILED {f}")
    print(f"bench smoke took {time.monotonic() - start:.0f} s")
    print(f"benchmarks: {passed} passed, {len(bad)} failed")
    return 0 if passed > 0 and not failures else 1


if __name__ == "__main__":
    sys.exit(main())
