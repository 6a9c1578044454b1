"""Output files: a failed, refused, concurrent or killed write never destroys or truncates a file."""
import os
import resource
import signal
import subprocess
import threading
import time
from pathlib import Path

import png
import png_check
from case import Case


def _small_file_limit():
    # An ignored SIGXFSZ survives exec: writes past the limit then fail with EFBIG, as on a full disk.
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (20000, 20000))


def cases(work):
    out = str(work / "shot.png")
    os.mkfifo(work / "pipe.png")
    (work / "folder.png").mkdir()
    (work / "folder.gltf").mkdir()
    os.symlink("/dev/full", work / "full.png")
    os.symlink("/dev/null", work / "null.png")
    result = [
        Case("device_through_link", ["-o", str(work / "full.png")], 2, names="full.png",
             reason="not a regular file", output=None,
             check=lambda rc, err, w: None if os.path.islink(w / "full.png") else "the link was removed"),
        Case("null_device", ["-o", str(work / "null.png")], 2, names="null.png", output=None),
        Case("fifo", ["-o", str(work / "pipe.png")], 2, names="pipe.png", max_seconds=20,
             check=lambda rc, err, w: None if (w / "pipe.png").is_fifo() else "the FIFO was replaced"),
        Case("directory", ["-o", str(work / "folder.png")], 2, names="folder.png",
             check=lambda rc, err, w: None if (w / "folder.png").is_dir() else "the folder was removed"),
        Case("missing_folder", ["-o", str(work / "no" / "such" / "x.png")], 2, names="x.png"),
        Case("export_into_folder", ["--export-gltf", str(work / "folder.gltf"), "-o", out], 2,
             names="folder.gltf", output=out),
        Case("full_disk_png", KILLED + ["-o", out], 1, names="shot.png", output=out, preexec=_small_file_limit),
        Case("full_disk_export", ["builtin:sphere:20000", "--export-gltf", str(work / "big.gltf"),
                                  "--size", "8x8", "-o", str(work / "ok.png")], 1, names="big.gltf",
             preexec=_small_file_limit),
        Case("writes_a_png", ["builtin:cube", "-o", out], 0, output=out),
    ]
    return result


# Killed mid-write: a picture written uncompressed (16 MiB at --png-level 0, in IDAT chunks of 256 KiB), so
# the temporary file grows over many writes the runner can see between.
KILLED = ["builtin:cube", "--size", "2048x2048", "--png-level", "0"]
KILL_AT = (0.0, 0.1, 0.4, 0.7)  # of the whole file's size; 0: the temporary file exists, nothing written yet


def _temporaries(folder, name):
    """The atomic write's temporary files for `name` (render/base/atomic_file.cpp: `.NAME.XXXXXX` beside it)."""
    return sorted(p for p in folder.iterdir() if p.name.startswith("." + name + "."))


def _kill_during_write(render, work, out, fraction, whole):
    """One run killed with SIGKILL as soon as the temporary file holds `fraction` of `whole` bytes (polled
    every millisecond). Returns (problems, how it landed: None where the run ended first)."""
    previous = png_check.write_previous(out)
    proc = subprocess.Popen([render] + KILLED + ["-o", str(out)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    at = None
    deadline = time.time() + 120
    while proc.poll() is None and time.time() < deadline:
        temps = _temporaries(work, out.name)
        try:
            size = temps[0].stat().st_size if temps else None
        except FileNotFoundError:  # renamed between the listing and the stat
            size = None
        if size is not None and size >= fraction * whole:
            proc.send_signal(signal.SIGKILL)
            at = size
            break
        time.sleep(0.001)
    rc = proc.wait(timeout=120)
    problems, landed = [], None
    if rc != -signal.SIGKILL:  # it ended before the kill (or between the last poll and the kill)
        return [], None
    if out.read_bytes() != previous:
        problems.append("the previous file was destroyed or changed")
    left = _temporaries(work, out.name)
    # SIGKILL leaves the temporary file (nothing can remove it): the one being written, never renamed over
    # the target, beside it under its hidden name, and a part of the PNG only.
    if len(left) != 1:
        problems.append("temporary files after the kill: %s" % [p.name for p in left])
    else:
        data = left[0].read_bytes()
        landed = (at, len(data))
        if len(data) >= whole or not png.structure_problem(data):
            problems.append("the temporary file is whole (%d bytes): the kill came after the write" % len(data))
    return problems, landed


def killed_while_writing(render, work):
    """SIGKILL at points in the write, each synchronised with the temporary file's growth: the target keeps
    the previous file byte for byte; the killed write's temporary file is the only one left; and the next
    run beside that leftover writes the picture whole and leaves no file of its own."""
    out = work / "killed.png"
    first = subprocess.run([render] + KILLED + ["-o", str(out)], capture_output=True, timeout=120)
    if first.returncode or not out.exists():
        return [("killed_while_writing", ["the run to kill does not write %s unkilled (exit %d)" % (
            out.name, first.returncode)])]
    whole = out.stat().st_size
    results = []
    for fraction in KILL_AT:
        problems, landed = [], None
        for _ in range(3):  # the run may finish between two polls: try again, and say so below
            problems, landed = _kill_during_write(render, work, out, fraction, whole)
            if landed or problems:
                break
        if not landed and not problems:
            problems.append("three runs ended before the kill (the write outran the polling)")
        leftover = _temporaries(work, out.name)
        if not problems:
            run = subprocess.run([render] + KILLED + ["-o", str(out)], capture_output=True, timeout=120)
            why = png_check.written_problem(str(out), out.read_bytes(), png_check.sentinel_png(), (2048, 2048))
            if run.returncode or why or png.structure_problem(out.read_bytes()):
                problems.append("the run after the kill: exit %d, %s" % (run.returncode, why or "not whole"))
            if _temporaries(work, out.name) != leftover:
                problems.append("the run after the kill left %s" % [p.name for p in _temporaries(work, out.name)])
        for p in leftover:
            p.unlink()
        shown = "killed_while_writing_%d%%" % round(100 * fraction)
        if landed:
            shown += " (killed at %d of %d bytes, %d on disk)" % (landed[0], whole, landed[1])
        results.append((shown, problems))
    return results


def extra(render, work):
    return killed_while_writing(render, work) + eight_writers(render, work)


def eight_writers(render, work):
    """Eight runs writing one path at once while a reader polls it: every poll finds a whole PNG."""
    out = work / "race.png"
    first = subprocess.run([render, "builtin:cube", "-o", str(out)], capture_output=True)
    if first.returncode or not out.exists():
        return [("eight_writers_and_a_reader", ["the first writer wrote no %s (exit %d)" % (
            out.name, first.returncode)])]
    stop = threading.Event()
    polls = {"n": 0, "bad": 0}

    def reader():
        while not stop.is_set():
            data = out.read_bytes()
            polls["n"] += 1
            if png.structure_problem(data):
                polls["bad"] += 1
            time.sleep(0.001)

    t = threading.Thread(target=reader)
    t.start()
    procs = [subprocess.Popen([render, "builtin:sphere:20000", "--size", "1024x1024", "--png-level", "6",
                               "-o", str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
             for _ in range(8)]
    codes = [p.wait(timeout=120) for p in procs]
    stop.set()
    t.join()
    problems = []
    if any(codes):
        problems.append("exit codes %s" % codes)
    if polls["bad"]:
        problems.append("%d of %d polls saw an empty or broken PNG" % (polls["bad"], polls["n"]))
    if png_check.problem(out.read_bytes()):
        problems.append("the final file is not a valid PNG")
    left = [p.name for p in work.iterdir() if p.name.startswith(".race.png.")]
    if left:
        problems.append("temporary files left: %s" % left)
    return [("eight_writers_and_a_reader (%d polls)" % polls["n"], problems)]
