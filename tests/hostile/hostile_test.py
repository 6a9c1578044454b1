#!/usr/bin/env python3
"""Hostile and extreme input against lightlab-render (and the editor, where a case asks for it).

Each family in families/*.py writes its own fixtures into the work folder (nothing is copied from
elsewhere) and returns cases. Every case is run under prlimit (address space and CPU time) with a
wall-clock limit, and the contract is checked:
  - no signal, within the time and memory limits;
  - exit 0 with a PNG this run wrote at the asked size (a marked 1x1 PNG is left at the path first: a
    run that leaves it, or writes elsewhere, fails), 1 with exactly one stderr line
    `lightlab-render: error: FILE: reason` that names the file and holds no control character, or 2 for
    usage; any other stderr line fails unless the case states the warning it expects;
  - an output file that existed before a failed run is still there, byte for byte;
  - where a case says so, the picture shows the model lit (png_check.lit_problem), or, too big to hold,
    passes the case's streamed check;
  - in the editor, the message line says the model opened (or gives the error), and it ends on SIGTERM.

usage: hostile_test.py LIGHTLAB_RENDER WORK_DIR [--family NAME] [--editor LIGHTLAB] [--sanitized]
Prints `N passed, N failed` last and exits non-zero on any failure.
"""
import argparse
import importlib.util
import os
import re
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
from gui_harness import Display, Editor  # noqa: E402  (the GUI tests' Xvfb and editor driver)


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


# The line the editor prints once its first picture is up, after any error (app/viewport_pane.cpp).
EDITOR_NOTE = re.compile(r"^lightlab: first picture [0-9.]+ ms after the load started \(.*\)$")


def check_stderr(stderr, case, rc, problems, program="lightlab-render", note=None, warnings=None):
    """stderr holds exactly what the case expects: on exit 1 or 2 one line, `PROGRAM: error: ...`, last;
    before it (and on exit 0, alone) one `PROGRAM: ...` line for each text in case.warnings. Anything
    else (a stack trace, a flood of warnings, a stray debug line) is a failure. Lines matching `note`
    (the editor's timing note) are let through wherever they are."""
    lines = [ln for ln in stderr.splitlines() if not (note and note.match(ln))]
    warnings = case.warnings if warnings is None else warnings
    if rc in (1, 2):
        if not lines or not lines[-1].startswith(program + ": error: "):
            problems.append("the last stderr line is not `%s: error: ...`: %r" % (program, stderr[-300:]))
            return
        line, rest = lines[-1], lines[:-1]
        if any(ord(c) < 32 or ord(c) == 127 for c in line):
            problems.append("control character in the error line: %r" % line[:300])
        if len(line) > case.max_line:
            problems.append("error line of %d characters" % len(line))
        if case.names and case.names not in line:
            problems.append("error line does not name %r: %r" % (case.names, line[:300]))
        if case.reason and case.reason not in line:
            problems.append("error line does not say %r: %r" % (case.reason, line[:300]))
    else:
        rest = lines
    unexpected = [ln for ln in rest if not (ln.startswith(program + ": ") and
                                            not ln.startswith(program + ": error: ") and
                                            any(w in ln for w in warnings))]
    if unexpected:
        problems.append("%d unexpected stderr line(s) (the case expects %s): %r" % (
            len(unexpected), list(warnings) or ("one error line" if rc in (1, 2) else "none"),
            "\n".join(unexpected)[:300]))
    missing = [w for w in warnings if not any(w in ln for ln in rest)]
    if missing:
        problems.append("no stderr line saying %s: %r" % (missing, stderr[:300]))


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
    previous = None
    if out:
        if case.keep_previous:
            previous = png_check.write_previous(out)
        elif os.path.lexists(out):
            os.remove(out)  # whatever is there after the run, this run wrote
    cmd = limited([render] + case.args, case)
    start = time.time()
    try:
        rc, err, usage = run_measured(cmd, limits(case)[0], work, case.preexec)
        if peak_mb(usage) > limits(case)[1]:
            problems.append("peak memory %.0f MB over %d MB" % (peak_mb(usage), limits(case)[1]))
    except subprocess.TimeoutExpired:
        return ["took longer than %d s" % limits(case)[0]]
    elapsed = time.time() - start
    stderr = err.decode("utf-8", "replace")
    if rc < 0:
        problems.append("killed by signal %d" % -rc)
    elif rc != case.expect:
        problems.append("exit %d, expected %d; stderr %r" % (rc, case.expect, stderr[:300]))
    else:
        check_stderr(stderr, case, rc, problems)
    if out:
        data = Path(out).read_bytes() if Path(out).exists() else None
        if rc == 0:
            why = png_check.written_problem(out, data, previous, case.size)
            if not why and case.big:
                why = case.big(data)
            elif not why:
                why = png_check.problem(data)
                if not why and case.lit is not None:
                    why = png_check.lit_problem(data, case.lit)
            if why:
                problems.append("output: " + why)
        elif previous is not None and data != previous:
            problems.append("the previous output was destroyed or changed by a failed run")
        elif previous is None and data is not None:
            problems.append("a failed run left an output file")
        leftovers = [p.name for p in Path(out).parent.iterdir() if p.name.startswith("." + Path(out).name + ".")]
        if leftovers:
            problems.append("temporary files left behind: %s" % leftovers)
    if case.check:
        why = case.check(rc, stderr, work)
        if why:
            problems.append(why)
    case.elapsed = elapsed
    return problems


def editor_message(editor):
    """The editor's message line as its UI map shows it ("" while none is shown)."""
    return editor.value("message") or ""


def run_editor_case(editor_exe, case, work, display):
    """The editor opens the model and says so on its message line: `Opened MODEL (N triangles)` with N > 0
    where lightlab-render draws it, the error (and that it shows the built-in pyramid instead) where
    lightlab-render refuses it, with the same one stderr line. It stays alive and ends on SIGTERM."""
    problems = []
    cmd = limited([editor_exe] + case.editor_args, case)
    try:
        ed = Editor(cmd[0], display, str(work), args=cmd[1:], name="editor_" + case.name, size="800x600",
                    wait_loaded=False)
    except RuntimeError as e:
        return ["did not start: %s" % e]
    model = case.editor_args[0]
    try:
        if case.expect == 0:
            opened = re.compile(r"^Opened %s \((\d+) triangles\)" % re.escape(model))
            m = ed.wait_for(lambda: opened.match(editor_message(ed)), "the message `Opened %s`" % model,
                            timeout=limits(case)[0])
            if int(m.group(1)) == 0:
                problems.append("opened with 0 triangles: %r" % editor_message(ed))
        else:
            text = ed.wait_for(lambda: editor_message(ed) if "(showing the built-in pyramid)" in
                               editor_message(ed) else None, "the error on the message line",
                               timeout=limits(case)[0])
            for want in (case.names, case.reason):
                if want and want not in text:
                    problems.append("the message line does not say %r: %r" % (want, text[:300]))
    except RuntimeError as e:
        problems.append(str(e).splitlines()[0] + "; message line %r" % editor_message(ed)[:300])
    if not ed.alive():
        problems.append("the editor exited (%s)" % ed.proc.returncode)
    else:
        ed.proc.send_signal(signal.SIGTERM)
        try:
            rc = ed.proc.wait(timeout=20)
            if rc != 0:
                problems.append("the editor ended with %s after SIGTERM" % rc)
        except subprocess.TimeoutExpired:
            ed.proc.kill()
            ed.proc.wait()
            problems.append("the editor did not end after SIGTERM (hung)")
    check_stderr(ed.output(), case, case.expect, problems, program="lightlab", note=EDITOR_NOTE,
                 warnings=case.editor_warnings)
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
    editor = os.path.abspath(a.editor) if a.editor else None
    passed = failed = 0
    display = None
    try:
        for name, fam in load_families(a.family):
            work = Path(a.work) / name
            shutil.rmtree(work, ignore_errors=True)
            work.mkdir(parents=True)
            # A family's cases(work), or cases(work, render) for one that renders references of its own.
            cases = fam.cases(work, render) if fam.cases.__code__.co_argcount == 2 else fam.cases(work)
            for extra_name, problems in (fam.extra(render, work) if hasattr(fam, "extra") else []):
                print("%s %s/%s%s" % ("ok  " if not problems else "FAIL", name, extra_name,
                                      "" if not problems else ": " + "; ".join(problems)), flush=True)
                passed += not problems
                failed += bool(problems)
            for case in cases:
                problems = run_case(render, case, work)
                if editor and case.editor_args is not None:
                    if display is None:
                        display = Display(size="1024x768")
                    problems += ["editor: " + p for p in run_editor_case(editor, case, work, display)]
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
