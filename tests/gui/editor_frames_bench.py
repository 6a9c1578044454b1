#!/usr/bin/env python3
"""By hand, not in ctest: what the editor's frames cost, each against a floor measured in the same run.

- Idle: the CPU an editor left alone uses over IDLE seconds (the target: under 5% of a core), against the
  CPU one UI-only frame costs (the panel hovered): how many frames' worth of CPU a second of idling takes.
- Light drag on MODEL (default builtin:sphere:1000000): the median whole frame (UI and present included,
  from the stats line) while only the light moves, against an orbit frame (a rasterisation) and a UI-only
  frame of the same editor.

usage: editor_frames_bench.py LIGHTLAB [MODEL] [RUNS]
editor_frames_test checks the behaviour these figures rest on (an idle editor draws no frames, a light
drag relights without rasterising).
"""
import os
import statistics
import sys
import tempfile
import time

from editor_frames_test import counters, delta, drag, find_sun, hover_panel
from gui_harness import Display, Editor, cpu_ticks

IDLE = 5.0


def cpu_seconds(ed):
    return cpu_ticks(ed.proc.pid) / os.sysconf("SC_CLK_TCK")


def idle_run(lightlab, display, out_dir):
    """(idle CPU share of a core, CPU seconds per UI-only frame, frames drawn while idle)."""
    ed = Editor(lightlab, display, out_dir, ["builtin:pyramid"], name="idle")
    try:
        ed.wait_for(lambda: ed.value("message") is None, "the load's message to time out", timeout=60)
        before = counters(ed)
        t0, c0 = time.time(), cpu_seconds(ed)
        time.sleep(IDLE)
        share = (cpu_seconds(ed) - c0) / (time.time() - t0)
        idle_frames = delta(counters(ed), before)["frames"]
        before, c0 = counters(ed), cpu_seconds(ed)
        hover_panel(ed, moves=80)
        d = delta(counters(ed), before)
        per_frame = (cpu_seconds(ed) - c0) / max(d["ui_only"], 1)
        return share, per_frame, idle_frames
    finally:
        ed.stop()


def frame_times(ed, action):
    samples = []
    action(samples)
    return statistics.median(float(s) for s in samples if s) if any(samples) else float("nan")


def drag_run(lightlab, display, out_dir, model):
    """(median light-only frame ms, median orbit frame ms, median UI-only frame ms, relight passes, rasters)."""
    ed = Editor(lightlab, display, out_dir, [model], name="drag")
    try:
        ed.wait_for(lambda: ed.value("firstPictureMs"), "the first picture", timeout=120)
        ed.xdo("mousemove", 450, 400)
        sun, _ = find_sun(ed, "bench_sun.png")
        if sun is None:
            raise RuntimeError("the sun handle is not in the viewport")
        before = counters(ed)
        light = frame_times(ed, lambda s: drag(ed, sun, (4, -2), 40, pause=0.12, samples=s))
        d = delta(counters(ed), before)
        orbit = frame_times(ed, lambda s: drag(ed, (120, 700), (4, 0), 20, pause=0.12, samples=s))

        def hover(samples):
            for i in range(30):
                ed.xdo("mousemove", 1000 + (i % 8) * 20, 80 + i * 12)
                time.sleep(0.12)
                samples.append(ed.value("frameMs"))

        ui = frame_times(ed, hover)
        return light, orbit, ui, d["relight"], d["raster"]
    finally:
        ed.stop()


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    lightlab = os.path.abspath(sys.argv[1])
    model = sys.argv[2] if len(sys.argv) > 2 else "builtin:sphere:1000000"
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    out_dir = tempfile.mkdtemp(prefix="lightlab_frames_bench_")
    display = Display(out_dir)
    med = statistics.median
    try:
        idle = [idle_run(lightlab, display, out_dir) for _ in range(runs)]
        shares = [100 * s for s, _, _ in idle]
        frames = [f * 1000 for _, f, _ in idle]
        ratios = [s / f for s, f, _ in idle]
        print("idle editor, %.0f s: median %.2f%% of a core  %s  (target: under 5%%)"
              % (IDLE, med(shares), ["%.2f" % v for v in shares]))
        print("a UI-only frame (the floor): median %.2f ms of CPU  %s" % (med(frames), ["%.2f" % v for v in frames]))
        print("idle CPU a second / a UI-only frame's CPU: median %.3f frames' worth  %s; frames drawn idle: %s"
              % (med(ratios), ["%.3f" % v for v in ratios], [n for _, _, n in idle]))
        drags = [drag_run(lightlab, display, out_dir, model) for _ in range(runs)]
        print("%s, light-only frame: median %.1f ms  %s  (%s relight passes, %s rasterisations)"
              % (model, med(d[0] for d in drags), ["%.1f" % d[0] for d in drags], [d[3] for d in drags],
                 [d[4] for d in drags]))
        print("orbit frame (a rasterisation): median %.1f ms  %s" % (med(d[1] for d in drags),
                                                                      ["%.1f" % d[1] for d in drags]))
        print("UI-only frame: median %.1f ms  %s" % (med(d[2] for d in drags), ["%.1f" % d[2] for d in drags]))
        print("ratio light-only / orbit frame: median %.2f  %s" % (med(d[0] / d[1] for d in drags),
                                                                   ["%.2f" % (d[0] / d[1]) for d in drags]))
        print("ratio light-only / UI-only frame: median %.2f  %s" % (med(d[0] / d[2] for d in drags),
                                                                     ["%.2f" % (d[0] / d[2]) for d in drags]))
    finally:
        display.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
