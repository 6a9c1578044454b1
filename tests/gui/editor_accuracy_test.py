#!/usr/bin/env python3
"""The Accuracy window as a user meets it, in the real editor under Xvfb: Measure runs on a worker
thread with a progress bar (frames keep coming and the light can be dragged meanwhile), the figures it
shows are those `lightlab-render --accuracy` prints for the same scene, settings and size, a click on a
plot point applies that choice and Ctrl+Z undoes it in one step, Cancel ends a measurement, the error
map view colours the model, and quitting in the middle of a measurement ends the editor promptly.

usage: editor_accuracy_test.py LIGHTLAB OUTPUT_DIR LIGHTLAB_RENDER
"""
import json
import os
import re
import subprocess
import sys
import time

from gui_harness import SUN_RGB, VIEW_BOX, Checks, Display, Editor, fresh_dir

check = Checks()
MEASURE_TIMEOUT = float(os.environ.get("LIGHTLAB_GUI_MEASURE_TIMEOUT", "180"))


def coloured_fraction(screen, box):
    """The share of pixels in box whose channels differ by more than 40: the grey sphere has none."""
    x0, y0, x1, y1 = box
    n = hits = 0
    for y in range(y0, y1, 3):
        for x in range(x0, x1, 3):
            p = screen.px(x, y)
            hits += max(p) - min(p) > 40
            n += 1
    return hits / max(n, 1)


def shown_figures(text):
    """The mean and the worst of an error cell as the window shows it ("3.19 / 80 /255")."""
    m = re.match(r"\s*([0-9.]+) / ([0-9.]+) /255\s*$", text or "")
    return (float(m.group(1)), float(m.group(2))) if m else None


def check_against_cli(ed, render, model, setup, out_dir):
    """The window's MSAA and shading figures against `lightlab-render MODEL --settings SETUP --size WxH
    --accuracy`, WxH the size the window says it measured at. Each cell shows the mean to 2 decimals and
    the worst to a whole step; the renders are the same llvmpipe's, so they must agree to that rounding."""
    size = ed.value("accuracy size")
    check(size is not None and re.match(r"^\d+x\d+$", size), "the window states the size it measured at (%s)" % size)
    if not size:
        return
    run = subprocess.run([render, model, "--settings", setup, "--size", size, "--accuracy",
                          "-o", os.path.join(out_dir, "cli.png")], capture_output=True, text=True, timeout=600)
    check(run.returncode == 0, "lightlab-render --accuracy ran (%s)" % run.stderr.strip()[-300:])
    if run.returncode != 0:
        return
    report = json.loads(run.stdout)
    check(report["size"] == [int(v) for v in size.split("x")], "the CLI measured at %s too (%s)" % (size, report["size"]))
    compared = 0
    for option in report["options"]:
        if option["option"] not in ("msaa", "shading"):
            continue
        for c in option["choices"]:
            key = "accuracy %s %s" % (option["option"], c["choice"])
            for cell, stat in (("error", c["error"]), ("exact", c.get("pixel_error"))):
                if stat is None:
                    check(ed.value(key + " " + cell) is None, "%s %s: the CLI has none, nor the window" % (key, cell))
                    continue
                shown = shown_figures(ed.value(key + " " + cell))
                ok = shown is not None and abs(shown[0] - stat["mean"]) <= 0.0051 and shown[1] == round(stat["max"])
                check(ok, "%s %s: the window shows %s, the CLI %.4f / %g" % (key, cell, shown, stat["mean"], stat["max"]))
                compared += 1
    check(compared >= 6, "the MSAA and shading rows were compared (%d figures)" % compared)
    off, four = shown_figures(ed.value("accuracy msaa 0 error")), shown_figures(ed.value("accuracy msaa 4 error"))
    check(off and four and four[0] < 0.5 * off[0],
          "the window shows 4x MSAA leaving well under half the edge error of none (%s, %s)" % (off, four))


def main():
    lightlab, out_dir = os.path.abspath(sys.argv[1]), fresh_dir(os.path.abspath(sys.argv[2]))
    render = os.path.abspath(sys.argv[3])
    setup = os.path.join(out_dir, "setup.json")
    # The light from +X puts the sun handle on the sphere's right, clear of the Accuracy window.
    with open(setup, "w") as f:
        json.dump({"light": {"direction": [-1, 0, 0]}}, f)
    display = Display(out_dir)
    ed = None
    try:
        ed = Editor(lightlab, display, out_dir, ["builtin:sphere:40000", "--settings", setup])

        def saved():
            text = ed.save(setup, at=(300, 760))
            time.sleep(0.1)
            return json.loads(text)

        def state():
            return ed.value("accuracy state")

        # ---- measure, with the viewport alive meanwhile
        sun = ed.grab("before.png").find(SUN_RGB, VIEW_BOX)  # found first: the scan takes a moment
        check(sun is not None, "the sun handle is visible")
        initial = saved()
        ed.click("accuracy measure sidebar")
        ed.wait_for(lambda: state() == "measuring", "the measurement to start")
        check(ed.item("accuracy cancel") is not None, "while measuring, the window shows Cancel beside its progress")
        # Frames while it measures: each reading of the UI map (written by a frame) that still says
        # "measuring" with a new elapsed text is a frame drawn during the measurement. A measurement that
        # blocked the UI would leave one text on show for as long as it ran; one that ended first leaves
        # no readings that say "measuring", and fails too: it showed nothing about frames. Read from the
        # start, the drag included: on an idle machine the measurement is over about a second in.
        seen = set()
        t_start = time.time()

        def sample():
            values = (ed.map() or {}).get("values", {})
            if values.get("accuracy state") != "measuring":
                return False
            seen.add(values.get("accuracy elapsed"))
            return True

        sample()
        dragged = False
        if sun is not None:
            ed.xdo("mousemove", sun[0], sun[1])
            time.sleep(0.2)
            check(state() == "measuring", "the drag starts while it measures")
            # A plain press on the handle, the first move sent with it: while it measures the editor reads
            # its events up to a tenth of a second late, by when the pointer is 18 px on, past the
            # handle's 14. The press must count where the button went down (the events' order), not
            # where the pointer is once it is read, or it starts an orbit instead of the light's drag.
            ed.xdo("mousedown", 1, "mousemove", sun[0] - 8, sun[1] - 16)
            for i in range(3, 16):
                time.sleep(0.03)
                sample()
                ed.xdo("mousemove", sun[0] - 4 * i, sun[1] - 8 * i)
            ed.xdo("mouseup", 1)
        while time.time() < t_start + 5.0 and len(seen) < 5 and sample():
            time.sleep(0.05)
        still = state()
        check(len(seen) >= 3, "frames keep coming while it measures (%d progress texts in readings that say "
              "measuring, over %.1f s; state then %s)" % (len(seen), time.time() - t_start, still))
        if sun is not None:
            after = ed.grab("dragged.png").find(SUN_RGB, VIEW_BOX)
            dragged = after is not None and after[1] < sun[1] - 40
            check(dragged, "the light followed the drag during the measurement (%s -> %s)" % (sun, after))

        ed.wait_for(lambda: state() == "done", "the measurement to finish", timeout=MEASURE_TIMEOUT)
        if dragged:
            check(ed.value("accuracy stale") == "1", "the light moved during the measurement: its report is stale")
        before = saved()
        if sun is not None:
            check(before["camera"] == initial["camera"],
                  "the press on the sun during the measurement did not orbit (camera %s -> %s)"
                  % (initial["camera"]["eye"], before["camera"]["eye"]))
        if dragged:
            check(before["light"]["direction"] != [-1, 0, 0], "the drag during the measurement changed the light")
        ed.click("accuracy measure")
        ed.wait_for(lambda: state() == "measuring", "the second measurement to start")
        ed.wait_for(lambda: state() == "done", "the second measurement to finish", timeout=MEASURE_TIMEOUT)
        check(ed.value("accuracy stale") == "0", "measured again, undisturbed, the report is current")
        ed.grab("plot.png")
        # The settings measured, saved (the orbit's camera, the dragged light), measured by lightlab-render
        check_against_cli(ed, render, "builtin:sphere:40000", setup, out_dir)
        check(saved() == before, "the settings the CLI measured are those the window measured")

        # ---- click a point, then undo. The picture's error axis (the default once shading and MSAA have
        # pixel errors) has no point for the weightings, which differ in degrees only.
        ed.click("accuracy axis degrees")
        point = ed.wait_for(lambda: ed.value("plot.weighting.angle"), "the angle weighting's point")
        x, y = (int(v) for v in point.split())
        ed.xdo("mousemove", x, y)
        time.sleep(0.3)
        ed.grab("hover.png")
        ed.xdo("click", 1)
        time.sleep(0.5)
        clicked = saved()
        check(clicked["normals"]["weighting"] == "angle" and clicked["normals"]["mode"] == "vertex",
              "clicking the angle point applies angle-weighted smooth normals (saved %s)" % clicked["normals"])
        check(clicked["light"] == before["light"], "the click changes nothing but its option")
        check(ed.value("accuracy stale") == "0", "applying a measured choice keeps the report current")
        ed.xdo("mousemove", 300, 760)
        ed.xdo("key", "ctrl+z")
        time.sleep(0.4)
        undone = saved()
        check(undone["normals"] == before["normals"], "one Ctrl+Z undoes the click (%s)" % undone["normals"])
        check(undone["light"] == before["light"], "and only the click: the drag before it stays")

        # ---- Cancel
        ed.click("accuracy measure")
        ed.wait_for(lambda: state() == "measuring", "the third measurement to start")
        ed.click("accuracy cancel")
        ed.wait_for(lambda: state() != "measuring", "the cancelled measurement to end", timeout=MEASURE_TIMEOUT)
        check(ed.value("accuracy status") == "cancelled", "Cancel ends the measurement as cancelled (%s)"
              % ed.value("accuracy status"))

        # ---- the error map, with face normals so the angles are large
        ed.click("accuracy show plot")  # closes the window, uncovering the model
        try:
            ed.wait_for(lambda: ed.item("accuracy measure") is None, "the Accuracy window to close", timeout=3)
        except RuntimeError:
            print("the first click on 'Show the plot' did not close the window: clicking again", flush=True)
            ed.click("accuracy show plot")
            ed.wait_for(lambda: ed.item("accuracy measure") is None, "the Accuracy window to close")
        ed.xdo("mousemove", 300, 760)
        ed.xdo("key", "n")
        time.sleep(0.5)
        box = (380, 330, 540, 490)  # inside the sphere, left of the sun handle
        plain = coloured_fraction(ed.grab("faces.png"), box)
        ed.click("error map")
        p99 = ed.wait_for(lambda: ed.value("error map p99"), "the error map")
        time.sleep(0.5)
        mapped = coloured_fraction(ed.grab("error_map.png"), box)
        check(plain < 0.05, "the lit picture is grey (%.0f%% coloured pixels)" % (100 * plain))
        check(mapped > 0.6, "the error map colours the model (%.0f%% coloured pixels)" % (100 * mapped))
        # The analytic figure: sphere:40000 is 100 rings of 200 segments on the unit sphere, where the exact
        # normal interpolated to a point p of a flat triangle is p itself, so its angle to the face normal n
        # is atan(|p x n| / (p . n)): 0 at the triangle's circumcentre, largest at its corners (1.131 deg on
        # the equator's cells). Its 99th percentile over the half seen from +Z is 1.119 deg by area, 1.123
        # by projected area and 1.126 in perspective from z = 5 (sampled on a 6x6 barycentric grid a
        # triangle), so how the pixels sample it moves it by hundredths (the editor shows 1.15): 1.12
        # within 0.06.
        check(abs(float(p99) - 1.12) < 0.06,
              "the face normals' 99th-percentile angle on sphere:40000 is the analytic 1.12 deg (%s)" % p99)

        # ---- quit in the middle of a measurement
        ed.click("accuracy measure sidebar")
        ed.wait_for(lambda: state() == "measuring", "the last measurement to start")
        started = time.time()
        ed.xdo("key", "ctrl+q")
        try:
            code = ed.proc.wait(timeout=MEASURE_TIMEOUT)
        except Exception:  # noqa: BLE001
            code = None
        check(code == 0, "Ctrl+Q during a measurement ends the editor cleanly (exit %s after %.1f s)"
              % (code, time.time() - started))
    except Exception as e:  # noqa: BLE001 - any failure of the harness is a test failure
        check(False, "harness: %s" % e)
    finally:
        if ed:
            if ed.alive():
                ed.stop()
            print(ed.output()[-2000:], flush=True)
        display.close()
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
