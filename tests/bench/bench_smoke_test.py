#!/usr/bin/env python3
"""tests/bench/bench_smoke.py against stand-in benchmark programs that write the JSON report Google
Benchmark writes (--benchmark_out): the smoke run passes when every program runs each benchmark it names
with positive ratios, and fails when a program is missing or exits non-zero, runs no benchmark or not one
it names, reports an error, gives a ratio that is not a positive number, or a cost ratio falls under its
floor; and it never passes on no benchmark at all.
usage: bench_smoke_test.py WORK_DIR
"""
import json
import os
import shutil
import stat
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bench_smoke  # noqa: E402


def good_runs(expected):
    """One benchmark for each name a program must run, with a ratio counter and what the floors need."""
    runs = []
    for prefix in expected:
        run = {"name": prefix + "/iterations:3/manual_time", "real_time": 10.0, "time_unit": "ms",
               "iterations": 3, "time_ratio": 0.9}
        for floor_prefix, counter, least in bench_smoke.FLOORS:
            if prefix.startswith(floor_prefix):
                run[counter] = least * 100
        runs.append(run)
    return runs


def write_program(path, runs, exit_code=0):
    """A stand-in benchmark program: writes `runs` as its report and exits with `exit_code`."""
    report = {"context": {"load_avg": [1.0, 1.0, 1.0]}, "benchmarks": runs}
    with open(path, "w") as f:
        f.write("#!/bin/sh\nfor a; do case $a in --benchmark_out=*) out=${a#--benchmark_out=};; esac; done\n"
                f"cat > \"$out\" <<'EOF'\n{json.dumps(report)}\nEOF\nexit {exit_code}\n")
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)


def smoke(work, name, change):
    """bench_smoke.py's exit status and output on a build tree of stand-ins, `change` applied to them."""
    build = os.path.join(work, name)
    shutil.rmtree(build, ignore_errors=True)
    bench_dir = os.path.join(build, "tests", "bench")
    os.makedirs(bench_dir)
    programs = {program: good_runs(expected) for program, _, expected in bench_smoke.RUNS}
    exits = {program: 0 for program in programs}
    change(programs, exits)
    for program, runs in programs.items():
        if runs is not None:
            write_program(os.path.join(bench_dir, program), runs, exits[program])
    p = subprocess.run([sys.executable, os.path.join(HERE, "bench_smoke.py"), build], capture_output=True,
                       text=True)
    return p.returncode, p.stdout


def first(programs, key=None):
    """The first run of the accuracy benchmarks (which carry the floors)."""
    runs = programs["accuracy_gl_bench"]
    return next(r for r in runs if key is None or key in r)


def main():
    work = sys.argv[1]
    os.makedirs(work, exist_ok=True)
    floor_counter = bench_smoke.FLOORS[0][1]
    # (case, change to the stand-ins, exit status, text the output must hold)
    cases = [
        ("all_run", lambda p, e: None, 0, "benchmarks: "),
        ("program_missing", lambda p, e: p.update(png_bench=None), 1, "png_bench: not built"),
        ("program_fails", lambda p, e: e.update(process_bench=3), 1, "process_bench: exit 3"),
        ("no_benchmark_ran", lambda p, e: p.update({k: [] for k in p}), 1, "benchmarks: 0 passed"),
        ("one_missing", lambda p, e: p["render_gl_bench"].pop(), 1, "did not run"),
        ("error", lambda p, e: first(p).update(error_occurred=True, error_message="no row msaa 4"), 1,
         "no row msaa 4"),
        ("nan_ratio", lambda p, e: first(p).update(time_ratio=float("nan")), 1, "not a positive ratio"),
        ("zero_ratio", lambda p, e: first(p).update(time_ratio=0.0), 1, "not a positive ratio"),
        ("under_floor", lambda p, e: first(p, floor_counter).update({floor_counter: 1.5}), 1,
         f"{floor_counter} = 1.5, not above"),
    ]
    wrong = []
    for name, change, status, text in cases:
        rc, out = smoke(work, name, change)
        last = out.strip().splitlines()[-1] if out.strip() else ""
        if rc != status or text not in out or not last.startswith("benchmarks: "):
            wrong.append(f"{name}: exit {rc} (want {status}), want {text!r} in:\n{out}")
    for w in wrong:
        print("FAIL " + w)
    print(f"bench_smoke: {len(cases) - len(wrong)} passed, {len(wrong)} failed")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
