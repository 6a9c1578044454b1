#!/usr/bin/env python3
"""What the editor's frames do, read from its stats line (through the UI map), and the threaded load.

- An editor left alone draws no frames: its frame counter stands still for IDLE_SECONDS.
- Hovering the panel for many frames draws no scene: the frames are UI-only, the renderer rasterises
  nothing. Orbiting draws the scene but recomputes no normals. Dragging the light relights the picture
  from the renderer's cached targets: relight passes, and no rasterisation.
- A big model opened and cancelled, and a broken file opened, leave the shown scene as it was.
Frame times and an idle editor's CPU are figures of tests/gui/editor_frames_bench.py, not checks here.

usage: editor_frames_test.py LIGHTLAB OUTPUT_DIR
"""
import os
import re
import subprocess
import sys
import time

from gui_harness import SUN_RGB, VIEW_BOX, Checks, Display, Editor, differing, fresh_dir

check = Checks()
COUNTERS = re.compile(r"raster (\d+) \| relight (\d+) \| normals (\d+) \| uploads (\d+) \| compiles (\d+) \| "
                      r"frames (\d+) \(ui-only (\d+)\)")
IDLE_SECONDS = 4.0  # long enough for a redraw loop (a frame asked for every frame, or on a timer) to show


def counters(ed):
    """The stats line's counters, once the input queue is drained and the frames have settled."""
    ed.wait_for(lambda: ed.value("inputQueued") == "0", "the input queue to drain")
    last, stable = None, 0
    deadline = time.time() + 10
    while time.time() < deadline and stable < 3:  # the same line three polls running: no frame pending
        now = (ed.value("counters"), ed.value("sceneDraws"))
        stable = stable + 1 if now == last else 0
        last = now
        time.sleep(0.15)
    m = COUNTERS.fullmatch(last[0] or "")
    if not m:
        raise RuntimeError("no counters in the stats line: %r" % (last[0],))
    keys = ["raster", "relight", "normals", "uploads", "compiles", "frames", "ui_only"]
    c = dict(zip(keys, (int(v) for v in m.groups())))
    c["scene_draws"] = int(last[1])
    return c


def delta(after, before):
    return {k: after[k] - before[k] for k in after}


def hover_panel(ed, moves=40):
    for i in range(moves):  # over the sidebar's widgets, one move a frame or so
        ed.xdo("mousemove", 1000 + (i % 8) * 20, 80 + i * 12)
        time.sleep(0.02)


def drag(ed, start, step, count, pause=0.03, samples=None):
    ed.xdo("mousemove", *start)
    time.sleep(0.3)
    ed.xdo("mousedown", 1)
    time.sleep(0.1)
    for i in range(1, count + 1):
        ed.xdo("mousemove", start[0] + step[0] * i, start[1] + step[1] * i)
        time.sleep(pause)
        if samples is not None:
            samples.append(ed.value("frameMs"))
    ed.xdo("mouseup", 1)


def find_sun(ed, name):
    shot = ed.grab(name)
    return shot.find(SUN_RGB, VIEW_BOX), shot


def open_model(ed, path):
    ed.xdo("key", "ctrl+o")
    ed.wait_for(lambda: ed.item("path")["active"], "the Open dialog's field")
    ed.xdo("key", "--delay", "0", "ctrl+a")
    ed.xdo("type", "--delay", "0", path)
    ed.xdo("key", "Return")


def idle(ed):
    """An editor with nothing to do sleeps until input: over IDLE_SECONDS its frame counter does not move.
    The load's message goes first (it asks for one frame when it times out), then the frames settle."""
    ed.wait_for(lambda: ed.value("message") is None, "the load's message to time out", timeout=60)
    # Quiet first (no frame for 2 s, within a minute), so a frame still due from the load, slow under the
    # sanitizers, lands before the window; an editor that keeps drawing is never quiet and fails below.
    before, deadline = counters(ed), time.time() + 60
    while time.time() < deadline:
        time.sleep(2.0)
        now = counters(ed)
        quiet, before = now["frames"] == before["frames"], now
        if quiet:
            break
    time.sleep(IDLE_SECONDS)  # the observation window: a slow machine draws no more frames when idle
    after = counters(ed)
    d = delta(after, before)
    check(d["frames"] == 0 and d["scene_draws"] == 0,
          "an idle editor draws no frames over %.0f s (%d frames, %d scene draws)"
          % (IDLE_SECONDS, d["frames"], d["scene_draws"]))


def frame_logic(lightlab, display, out_dir):
    ed = Editor(lightlab, display, out_dir, ["builtin:sphere:20000"], name="logic")
    try:
        ed.xdo("mousemove", 450, 400)
        time.sleep(0.5)
        idle(ed)
        c0 = counters(ed)
        hover_panel(ed)
        c1 = counters(ed)
        d = delta(c1, c0)
        print("hover: %s" % d, flush=True)
        check(d["frames"] > 5, "hovering the panel ran frames (%d)" % d["frames"])
        check(d["scene_draws"] == 0 and d["ui_only"] == d["frames"],
              "hovering the panel for %d frames drew the scene 0 times (%d)" % (d["frames"], d["scene_draws"]))
        check(d["raster"] == 0, "hovering the panel rasterised nothing (%d)" % d["raster"])
        check(d["frames"] <= 40 + 6, "40 cursor moves queued no extra frames (%d frames)" % d["frames"])

        # Orbit on empty viewport space (the sphere's corner, away from the gizmo).
        orbit_before = counters(ed)
        drag(ed, (120, 700), (8, 0), 15)
        d = delta(counters(ed), orbit_before)
        print("orbit: %s" % d, flush=True)
        check(d["scene_draws"] > 0, "orbiting redrew the scene (%d)" % d["scene_draws"])
        check(d["normals"] == 0, "orbiting recomputed no normals (%d)" % d["normals"])
        check(d["uploads"] == 0, "orbiting uploaded nothing (%d)" % d["uploads"])

        sun, _ = find_sun(ed, "logic_sun.png")
        if check(sun is not None, "the sun handle is in the viewport"):
            light_before = counters(ed)
            drag(ed, sun, (6, -3), 20)
            d = delta(counters(ed), light_before)
            print("light drag: %s" % d, flush=True)
            check(d["scene_draws"] > 0, "dragging the light redrew the picture (%d)" % d["scene_draws"])
            check(d["normals"] == 0 and d["uploads"] == 0, "dragging the light recomputed and uploaded nothing")
            # Orbiting left the cached targets for this camera: every light-only frame is a relight pass.
            check(d["relight"] > 0, "dragging the light relit the picture (%d relight passes)" % d["relight"])
            check(d["raster"] == 0, "dragging the light rasterised nothing (%d)" % d["raster"])
    finally:
        ed.stop()


def cancel_and_broken(lightlab, display, out_dir):
    big = os.path.join(out_dir, "big.glb")
    render = os.path.join(os.path.dirname(lightlab), "lightlab-render")
    subprocess.run([render, "builtin:sphere:6000000", "--export-gltf", big, "-o", os.path.join(out_dir, "big.png")],
                   check=True, capture_output=True, timeout=300)
    broken = os.path.join(out_dir, "broken.gltf")
    with open(broken, "w") as f:
        f.write('{"asset": {"version": "2.0"}, "buffers": [{"byteLength": 12, "uri": "missing.bin"}], ')  # cut short

    ed = Editor(lightlab, display, out_dir, ["builtin:torus"], name="load")
    try:
        ed.xdo("mousemove", 450, 760)
        time.sleep(0.5)
        shown = ed.grab("load_0_torus.png")

        # A big model, cancelled while it loads: the torus stays, and stays editable meanwhile.
        patch = (380, 150, 520, 250)  # the torus's upper arm, lit from the left
        open_model(ed, big)
        loading = ed.wait_for(lambda: ed.value("loading"), "the progress bar", timeout=20)
        ed.xdo("key", "a")  # ambient up while the model loads
        t0 = time.time()
        ed.click("loadCancel")
        ed.wait_for(lambda: ed.value("loading") is None, "the progress bar to go", timeout=10)
        print("progress: %s; the bar went %.2f s after Cancel was sent" % (loading, time.time() - t0), flush=True)
        message = ed.wait_for(lambda: ed.value("message"), "the message")
        check(message.startswith("Cancelled loading") and "current scene is kept" in message,
              "Cancel says so in one line: %r" % message)
        time.sleep(2.0)  # long enough for the cancelled load to have finished had it been kept
        check("Opened" not in (ed.value("message") or ""), "the cancelled model never replaces the torus")
        after = ed.grab("load_2_cancelled.png")
        lit0, lit1 = shown.mean(*patch), after.mean(*patch)
        check(lit1 > lit0 + 5, "the torus is shown, with the ambient change made while the model loaded "
                               "(mean %.1f -> %.1f)" % (lit0, lit1))

        # A broken file: a one-line error, the torus stays.
        before = ed.grab("load_3_before_broken.png")
        open_model(ed, broken)
        message = ed.wait_for(lambda: ed.value("message") if "broken.gltf" in (ed.value("message") or "") else None,
                              "the error for broken.gltf")
        check("\n" not in message and "current scene is kept" in message, "the broken file's one-line error: %r"
              % message)
        time.sleep(0.5)
        kept = ed.grab("load_4_after_broken.png")
        check(ed.alive(), "the editor lives")
        check(differing(before, kept, (150, 150, 750, 680)) == 0, "the torus is still shown after the broken file")
    finally:
        ed.stop()


def main():
    lightlab, out_dir = os.path.abspath(sys.argv[1]), fresh_dir(os.path.abspath(sys.argv[2]))
    display = Display(out_dir)
    try:
        frame_logic(lightlab, display, out_dir)
        cancel_and_broken(lightlab, display, out_dir)
    except RuntimeError as e:
        check(False, str(e))
    finally:
        display.close()
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
