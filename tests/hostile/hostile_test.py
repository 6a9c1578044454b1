#!/usr/bin/env python3
"""Hostile and extreme input against lightlab-render (and the editor, where a case asks for it).

Each family in families/*.py writes its own fixtures into the work folder (nothing is copied from
elsewhere) and returns cases. Every case is run under prlimit (address space and CPU time) with a
wall-clock limit, and the contract is checked:
  - no signal, within the time and memory limits;
  - exit 0 with a valid PNG, 1 with exactly one stderr line `lightlab-render: error: FILE: reason` that
    names the file and holds no control character, or 2 for usage;
  - an output file that existed before a failed or killed run is still there, byte for byte;
  - where a case says so, the picture shows the model lit: enough covered pixels and none darker than
    the ambient floor.

usage: hostile_test.py LIGHTLAB_RENDER WORK_DIR [--family NAME] [--editor LIGHTLAB] [--sanitized]
Prints `N passed, N failed` last and exits non-zero on any failure.
"""
import argparse
import importlib.util
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
for folder in (HERE, HERE.parent / "pylib", HERE.parent / "gui"):  # png.py and gui_harness.py are shared
    sys.path.insert(0, str(folder))
import png_check  # noqa: E402  (beside this file)
from case import Case  # noqa: E402
from gui_harness import Display, editor_env  # noqa: E402  (the GUI tests' Xvfb and editor environment)


def load_families(only):
    fams = []
    for path in sorted((HERE / "families").glob("*.py")):
        if only and path.stem != only:
            continue
        spec = importlib.util.spec_from_file_location("family_" + path.stem, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        fams.append((path.stem, mod))
    return fams


SANITIZED = False  # under AddressSanitizer: no address-space limit (its shadow memory is reserved
                  # up front), and more time and memory for its own bookkeeping
SANITIZER_FACTOR = 3


def limits(case):
    """(seconds, MB) this case may take on this build."""
    factor = SANITIZER_FACTOR if SANITIZED else 1
    return case.max_seconds * factor, case.max_mb * factor


def limited(cmd, case):
    seconds, mb = limits(case)
    if SANITIZED:
        return ["prlimit", "--cpu=%d" % (seconds + 5), "--"] + cmd
    return ["prlimit", "--as=%d" % (mb * 1024 * 1024), "--cpu=%d" % (seconds + 5), "--"] + cmd


def peak_mb(usage):
    return usage.ru_maxrss / 1024.0  # kilobytes on Linux


def check_error_line(stderr, case, problems, program="lightlab-render"):
    lines = stderr.splitlines()
    errors = [ln for ln in lines if ln.startswith(program + ": error: ")]
    if len(errors) != 1:
        problems.append("expected one error line, got %d stderr lines: %r" % (len(lines), stderr[:300]))
        return
    line = errors[0]
    if any(ord(c) < 32 or ord(c) == 127 for c in line):
        problems.append("control character in the error line: %r" % line[:300])
    if len(line) > case.max_line:
        problems.append("error line of %d characters" % len(line))
    if case.names and case.names not in line:
        problems.append("error line does not name %r: %r" % (case.names, line[:300]))
    if case.reason and case.reason not in line:
        problems.append("error line does not say %r: %r" % (case.reason, line[:300]))


def run_measured(cmd, seconds, work, preexec):
    """Runs cmd to its end; returns (exit code, stderr bytes, its resource usage). Raises TimeoutExpired."""
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, cwd=work, preexec_fn=preexec)
        deadline = time.time() + seconds
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.time() > deadline:
                proc.kill()
                proc.wait()
                raise subprocess.TimeoutExpired(cmd, seconds)
            time.sleep(0.02)
        proc.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        return proc.returncode, err.read(), usage


def run_case(render, case, work):
    problems = []
    out = case.output
    sentinel = None
    if out and case.keep_previous:
        sentinel = png_check.sentinel_png()
        Path(out).write_bytes(sentinel)
    cmd = limited([render] + case.args, case)
    start = time.time()
    try:
        if case.kill_after is not None:
            proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=work)
            time.sleep(case.kill_after)
            proc.send_signal(signal.SIGKILL)
            _, err = proc.communicate(timeout=limits(case)[0])
            rc = None
        else:
            rc, err, usage = run_measured(cmd, limits(case)[0], work, case.preexec)
            if peak_mb(usage) > limits(case)[1]:
                problems.append("peak memory %.0f MB over %d MB" % (peak_mb(usage), limits(case)[1]))
    except subprocess.TimeoutExpired:
        return ["took longer than %d s" % limits(case)[0]]
    elapsed = time.time() - start
    stderr = err.decode("utf-8", "replace")
    if rc is not None:
        if rc < 0:
            problems.append("killed by signal %d" % -rc)
        elif rc != case.expect:
            problems.append("exit %d, expected %d; stderr %r" % (rc, case.expect, stderr[:300]))
        elif rc in (1, 2):
            check_error_line(stderr, case, problems)
    if out:
        data = Path(out).read_bytes() if Path(out).exists() else None
        if rc == 0:
            why = png_check.problem(data)
            if why:
                problems.append("output: " + why)
            elif case.lit is not None:
                why = png_check.lit_problem(data, *case.lit)
                if why:
                    problems.append(why)
        elif sentinel is not None:
            # After a failed or killed run the previous file is whole, or (killed late) the new one is.
            if data != sentinel and (rc is not None or png_check.problem(data)):
                problems.append("the previous output was destroyed or left broken")
        leftovers = [p.name for p in Path(out).parent.iterdir() if p.name.startswith("." + Path(out).name + ".")]
        if leftovers and rc is not None:
            problems.append("temporary files left behind: %s" % leftovers)
    if case.check:
        why = case.check(rc, stderr, work)
        if why:
            problems.append(why)
    case.elapsed = elapsed
    return problems


def run_editor_case(editor, case, work, display):
    """The editor opens the model, reports the failure (or shows it), and stays alive and responsive."""
    env = editor_env(display, str(Path(work) / "editor_config"))  # no leak check, as in tests/gui
    log = Path(work) / ("editor_%s.log" % case.name)
    cmd = limited([editor, "--size", "800x600"] + case.editor_args, case)
    with open(log, "wb") as f:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=f, env=env, cwd=work)
    problems = []
    seconds = limits(case)[0]
    deadline = time.time() + seconds
    while time.time() < deadline and proc.poll() is None:
        text = log.read_text("utf-8", "replace")
        if case.expect == 0 and time.time() > deadline - seconds + 3:
            break
        if case.expect != 0 and "error:" in text:
            break
        time.sleep(0.2)
    if proc.poll() is not None:
        problems.append("the editor exited (%s)" % proc.returncode)
    else:
        proc.send_signal(signal.SIGTERM)
        try:
            rc = proc.wait(timeout=20)
            if rc != 0:
                problems.append("the editor ended with %s after SIGTERM" % rc)
        except subprocess.TimeoutExpired:
            proc.kill()
            problems.append("the editor did not end after SIGTERM (hung)")
    text = log.read_text("utf-8", "replace")
    if case.expect != 0:
        check_error_line(text, case, problems, program="lightlab")
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("render")
    ap.add_argument("work")
    ap.add_argument("--family")
    ap.add_argument("--editor")
    ap.add_argument("--sanitized", action="store_true",
                    help="the programs are built with AddressSanitizer: no address-space limit, 3x the time")
    a = ap.parse_args()
    global SANITIZED
    SANITIZED = a.sanitized
    if not shutil.which("prlimit"):
        print("hostile_test: prlimit (util-linux) is missing")
        return 1
    render = os.path.abspath(a.render)
    passed = failed = 0
    display = None
    try:
        for name, fam in load_families(a.family):
            work = Path(a.work) / name
            shutil.rmtree(work, ignore_errors=True)
            work.mkdir(parents=True)
            cases = fam.cases(work)
            for extra_name, problems in (fam.extra(render, work) if hasattr(fam, "extra") else []):
                print("%s %s/%s%s" % ("ok  " if not problems else "FAIL", name, extra_name,
                                      "" if not problems else ": " + "; ".join(problems)), flush=True)
                passed += not problems
                failed += bool(problems)
            for case in cases:
                problems = run_case(render, case, work)
                if a.editor and case.editor_args is not None:
                    if display is None:
                        display = Display(size="1024x768")
                    problems += ["editor: " + p for p in run_editor_case(a.editor, case, work, display)]
                status = "ok  " if not problems else "FAIL"
                print("%s %s/%s (%.1f s)%s" % (status, name, case.name, getattr(case, "elapsed", 0.0),
                                              "" if not problems else ": " + "; ".join(problems)), flush=True)
                passed += not problems
                failed += bool(problems)
            print("family %s: %d cases" % (name, len(cases)), flush=True)
    finally:
        if display:
            display.close()
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed or not passed else 0


if __name__ == "__main__":
    sys.exit(main())
