#!/usr/bin/env python3
"""By hand, not in ctest: how long a model takes to reach its first picture in the editor, against
lightlab-render's whole process for the same file at the viewport's size, run alternately.

usage: first_picture_bench.py LIGHTLAB LIGHTLAB_RENDER MODEL [RUNS]
The editor reports "first picture N ms after the load started" on stderr; the bench also times it from
its launch (window, GL context and ImGui set-up included).
"""
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

from gui_harness import Display, editor_env

VIEWPORT = "920x781"  # the viewport of a 1280x800 editor with the default 360-unit panel
FIRST = re.compile(r"first picture ([0-9.]+) ms after the load started")


def editor_run(lightlab, display, model, out_dir):
    env = editor_env(display, os.path.join(out_dir, "config"))
    log_path = os.path.join(out_dir, "editor.log")
    with open(log_path, "w") as log:
        t0 = time.time()
        proc = subprocess.Popen([lightlab, model, "--size", "1280x800"], env=env, stdout=log, stderr=log)
        try:
            while time.time() - t0 < 120:
                m = FIRST.search(open(log_path).read())
                if m:
                    return time.time() - t0, float(m.group(1)) / 1000.0
                time.sleep(0.005)
            raise RuntimeError("no first picture: " + open(log_path).read())
        finally:
            proc.terminate()
            proc.wait()


def render_run(render, model, out_dir):
    t0 = time.time()
    subprocess.run([render, model, "--size", VIEWPORT, "-o", os.path.join(out_dir, "r.png")], check=True,
                   capture_output=True)
    return time.time() - t0


def main():
    lightlab, render, model = (os.path.abspath(a) if i < 2 else a for i, a in enumerate(sys.argv[1:4]))
    runs = int(sys.argv[4]) if len(sys.argv) > 4 else 5
    out_dir = tempfile.mkdtemp(prefix="lightlab_first_picture_")
    display = Display(out_dir)
    try:
        rend, launch, load = [], [], []
        for _ in range(runs):
            rend.append(render_run(render, model, out_dir))
            a, b = editor_run(lightlab, display, model, out_dir)
            launch.append(a)
            load.append(b)
        med = statistics.median
        print("lightlab-render whole process: median %.3f s  %s" % (med(rend), ["%.3f" % r for r in rend]))
        print("editor, load start to first picture: median %.3f s  %s" % (med(load), ["%.3f" % r for r in load]))
        print("editor, launch to first picture: median %.3f s  %s" % (med(launch), ["%.3f" % r for r in launch]))
        ratios = [b / a for a, b in zip(rend, load)]
        print("ratio (load start to first picture / lightlab-render), per pair: median %.2f  %s"
              % (med(ratios), ["%.2f" % r for r in ratios]))
        ratios = [b / a for a, b in zip(rend, launch)]
        print("ratio (launch to first picture / lightlab-render), per pair: median %.2f  %s"
              % (med(ratios), ["%.2f" % r for r in ratios]))
    finally:
        display.close()


if __name__ == "__main__":
    main()
