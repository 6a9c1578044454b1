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
    big = ["builtin:sphere:20000", "--size", "2048x2048", "--png-level", "9"]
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
        Case("full_disk_png", big + ["-o", out], 1, names="shot.png", output=out, preexec=_small_file_limit),
        Case("full_disk_export", ["builtin:sphere:20000", "--export-gltf", str(work / "big.gltf"),
                                  "--size", "8x8", "-o", str(work / "ok.png")], 1, names="big.gltf",
             preexec=_small_file_limit),
        Case("writes_a_png", ["builtin:cube", "-o", out], 0, output=out),
    ]
    for i, delay in enumerate((0.4, 0.9, 1.6)):
        result.append(Case("killed_while_writing_%d" % i, big + ["-o", out], 0, output=out,
                           kill_after=delay))
    return result


def extra(render, work):
    """Eight runs writing one path at once while a reader polls it: every poll finds a whole PNG."""
    out = work / "race.png"
    subprocess.run([render, "builtin:cube", "-o", str(out)], check=True, capture_output=True)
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
