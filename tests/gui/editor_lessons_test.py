"""The classroom tools in the real editor under Xvfb: load a lesson preset and undo it (the picture before
it comes back), switch the split view's modes, drag the A/B wipe, play and pause the light sweep, export a
sweep (the files, their sizes, and frames that light the model from the sweep's angles), and take a
screenshot of the split view as shown; at 1600x1000 and at 1024x700 (where the sidebar scrolls).
usage: editor_lessons_test.py LIGHTLAB OUT_DIR"""
import glob
import json
import math
import os
import sys
import time

import gui_harness
from gui_harness import Checks, Display, Screen, differing, fresh_dir, png


class Editor(gui_harness.Editor):
    """The harness's editor at a window size of our choosing, with items scrolled into view before a click."""

    def __init__(self, lightlab, display, out_dir, size, shots):
        self.size = [int(v) for v in size.split("x")]
        super().__init__(lightlab, display, out_dir, ["--screenshot-dir", shots], name="lessons_" + size, size=size)

    def visible(self, name):
        it = self.item(name)
        bottom = self.size[1] - 4
        pinned = self.item("accuracy measure sidebar")  # the panel's bottom block: Accuracy & cost, stats
        if pinned and not name.startswith("lesson:"):  # (the lesson menu's popup floats over it)
            row = pinned["rect"][3] - pinned["rect"][1]
            bottom = min(bottom, pinned["rect"][1] - 2 * row)  # above its header
        return it and it["rect"][1] > 20 and it["rect"][3] < bottom

    def click(self, name, button=1):
        deadline = time.time() + 3.0  # a popup's items appear a frame after it opens
        while not self.item(name) and time.time() < deadline:
            time.sleep(0.05)
        for _ in range(30):
            if self.visible(name):
                break
            lesson = self.item("lesson") or self.item("split:Off")
            x = int(lesson["rect"][0] + 30) if lesson else self.size[0] - 100
            self.xdo("mousemove", x, self.size[1] // 2)
            self.xdo("click", "5" if (not self.item(name) or self.item(name)["rect"][1] > 20) else "4")
            time.sleep(0.25)
        where = super().click(name, button)
        time.sleep(0.3)  # the click's frame, so the next map read sees the layout it left
        return where

    def pick_lesson(self, lesson, loaded):
        """Opens the lesson combo and picks `lesson` until `loaded()` holds: on a loaded machine a click can
        land in the frame before the popup is laid out, and the combo closes without a choice."""
        for _ in range(4):
            self.click("lesson")
            try:
                self.wait_for(lambda: self.item("lesson:" + lesson), "the lesson menu", timeout=5)
                self.click("lesson:" + lesson)
                self.wait_for(loaded, "the lesson " + lesson, timeout=10)
                return
            except RuntimeError:
                if not self.alive():
                    raise
                self.xdo("key", "Escape")
                time.sleep(0.5)
        raise RuntimeError("the lesson " + lesson + " did not load")

    def viewport(self):
        return [float(v) for v in self.wait_for(lambda: self.value("viewportRect"), "the viewport").split()]


def same_picture(a, b, box):
    """Equal within the tolerance these checks state: at most 0.05% of the box's pixels differ by more than
    8 levels in a channel (the same renderer draws the same settings: none should)."""
    return differing(a, b, box) <= (box[2] - box[0]) * (box[3] - box[1]) // 2000


def poll_grab(editor, name, predicate, timeout=60):
    """Screenshots until `predicate(screen)` holds: (the last one, whether it held). Polled, since a
    frame may take a while under the sanitizers; `timeout` is generous."""
    deadline = time.time() + timeout
    while True:
        screen = editor.grab(name)
        held = predicate(screen)
        if held or time.time() > deadline:
            return screen, held
        time.sleep(0.3)


def white_column(screen, x, y0, y1):
    return all(min(screen.px(x, y)) > 200 for y in range(y0, y1, 7))


def gray_samples(image, step=3):
    """Every `step`-th pixel's channel sum, by rows: {(x, y): sum}."""
    w, h, ch, rows = image.width, image.height, image.channels, image.rows
    return {(x, y): rows[y][x * ch] + rows[y][x * ch + 1] + rows[y][x * ch + 2]
            for y in range(0, h, step) for x in range(0, w, step)}


# The front face of the built-in pyramid (render/scene/builtin_models.cpp: corners (1, -1, 0.5773), (0, 1, 0),
# (-1, -1, 0.5773)): (v1 - v0) x (v2 - v0) = (0, 1.1546, 4), normalised.
FRONT_NORMAL = (0.0, 1.1546 / math.hypot(1.1546, 4.0), 4.0 / math.hypot(1.1546, 4.0))


def sweep_frames(frames, size, check):
    """The exported frames light the model from the sweep's angles, FROM -90 to TO 90 degrees of azimuth
    in 15-degree steps (sweep.hpp: 0 = from +Z, -90 = from -X), the elevation held: each frame's settings
    chunk says so, and each frame differs from the one before. The lesson's camera looks at the pyramid's
    front face along -Z, so a frame's mean brightness over the face is its texture's times ambient +
    diffuse * max(0, n . l) (the seed's equation, linear output): the 13 means must follow it within 2%."""
    images = [png.read(f) for f in frames]
    meta = [json.loads(im.text.get("lightlab:settings", "null") or "null") for im in images]
    if not check("%s: every sweep frame carries its settings" % size, all(meta)):
        return
    froms = []
    for m in meta:
        d = m["light"]["direction"]
        n = math.sqrt(sum(c * c for c in d))
        froms.append([-c / n for c in d])
    azimuths = [math.degrees(math.atan2(f[0], f[2])) for f in froms]
    want = [-90.0 + 15.0 * i for i in range(13)]
    check("%s: frame i lights from azimuth -90 + 15 i degrees (%s)" % (size, ["%.1f" % a for a in azimuths]),
          all(abs(a - b) < 0.05 for a, b in zip(azimuths, want)))
    check("%s: the sweep holds the elevation" % size, max(f[1] for f in froms) - min(f[1] for f in froms) < 1e-4)

    samples = [gray_samples(im) for im in images]
    corner = samples[0][(0, 0)]  # the background
    model = [k for k in samples[0] if any(abs(sm[k] - corner) > 24 for sm in samples)]
    # The same renderer and inputs give the same bytes: any difference is the light's.
    changed = [sum(1 for k in model if a[k] != b[k]) for a, b in zip(samples, samples[1:])]
    check("%s: each frame differs from the one before over most of the model (%d sampled pixels; %s changed)"
          % (size, len(model), changed), len(model) > 500 and min(changed) > len(model) // 2)
    middle = sum(1 for k in model if samples[6][k] > samples[0][k] + 24)
    check("%s: lit from the front (0 degrees), the face is brighter than lit from the side (-90) over %d of its "
          "%d sampled pixels" % (size, middle, len(model)), middle > len(model) * 9 // 10)

    cam = meta[0]["camera"]
    facing = abs(cam["eye"][0]) < 1e-3 and abs(cam["eye"][1]) < 1e-3 and cam["eye"][2] > 1.0 and \
        all(m["camera"] == cam for m in meta) and all(m["normals"]["mode"] == "face" for m in meta)
    if not check("%s: the frames look at the pyramid's front face along -Z with face normals (camera %s)"
                 % (size, cam), facing):
        return
    means = [sum(sm[k] for k in model) / len(model) for sm in samples]
    light = [m["light"]["ambientIntensity"] + m["light"]["diffuseIntensity"] *
             max(0.0, sum(a * b for a, b in zip(FRONT_NORMAL, f))) for m, f in zip(meta, froms)]
    scale = sum(a * b for a, b in zip(means, light)) / sum(e * e for e in light)  # the texture's mean
    worst = max(abs(m / (scale * e) - 1.0) for m, e in zip(means, light))
    check("%s: the face's brightness follows ambient + diffuse * cos over the sweep, within 2%% (worst %.2f%%; "
          "means %s)" % (size, 100 * worst, ["%.0f" % m for m in means]), worst < 0.02)


def session(lightlab, out, size, check):
    shots = fresh_dir(os.path.join(out, "shots_" + size))
    display = Display(out, size)
    editor = None
    try:
        editor = Editor(lightlab, display, out, size, shots)
        vx, vy, vw, vh = editor.viewport()
        box = (int(vx) + 4, int(vy) + 40, int(vx + vw) - 4, int(vy + vh) - 60)  # under the labels, over the message

        # The picture before any lesson, the pointer where the undo below is pressed (over the viewport, so
        # keys go to the window), twice the same so no frame is pending.
        here = (int(vx + vw / 4), int(vy + vh / 2))
        editor.xdo("mousemove", *here)
        previous = [editor.grab("before_lesson_%s.png" % size)]

        def settled(sh):
            same = differing(previous[0], sh, box) == 0
            previous[0] = sh
            return same

        before, _ = poll_grab(editor, "before_lesson_%s.png" % size, settled, timeout=30)

        # A lesson: its model, settings, split view and one-line explanation.
        editor.pick_lesson("face_vs_vertex", lambda: editor.value("splitMode") == "side by side")
        check("%s: the lesson's explanation is shown" % size,
              "face normals" in (editor.value("lessonExplanation") or ""))
        time.sleep(0.5)
        side = editor.grab("side_%s.png" % size)
        mid = int(vx + vw / 2)
        check("%s: side by side, the divider in the middle" % size,
              white_column(side, mid, int(vy + 40), int(vy + vh - 60)) or
              white_column(side, mid - 1, int(vy + 40), int(vy + vh - 60)))

        # Loading the lesson was one undoable edit: one undo takes all of its settings back (the split view
        # is the panel's, not a setting: with it off, the picture is the one before the lesson), redo
        # brings back exactly the lesson's picture.
        editor.xdo("mousemove", *here)
        time.sleep(0.2)
        editor.xdo("key", "ctrl+z")
        poll_grab(editor, "undone_split_%s.png" % size, lambda sh: differing(side, sh, box) > 500)
        editor.click("split:Off")
        editor.wait_for(lambda: editor.value("splitMode") == "off", "the split view off")
        editor.xdo("mousemove", *here)
        undone, back = poll_grab(editor, "undone_%s.png" % size, lambda sh: same_picture(before, sh, box))
        check("%s: one undo takes the lesson's settings back: the picture before it (%d pixels differ)"
              % (size, differing(before, undone, box)), back)
        editor.click("split:Side by side")
        editor.wait_for(lambda: editor.value("splitMode") == "side by side", "the split view again")
        editor.xdo("mousemove", *here)
        time.sleep(0.2)
        editor.xdo("key", "ctrl+shift+z")
        redone, again = poll_grab(editor, "redone_%s.png" % size, lambda sh: differing(side, sh, box) == 0)
        check("%s: redo gives the lesson's picture again (%d pixels differ)" % (size, differing(side, redone, box)),
              again)

        # F12 takes the split view as shown: the divider is in the PNG too.
        editor.xdo("key", "F12")
        shot = editor.wait_for(lambda: glob.glob(os.path.join(shots, "pyramid_0*.png")), "the screenshot")[0]
        time.sleep(0.5)
        s = Screen(shot)
        check("%s: the screenshot shows the split (a white divider at its middle)" % size,
              white_column(s, s.w // 2 - 1, 40, s.h - 40) or white_column(s, s.w // 2, 40, s.h - 40))

        # The modes.
        editor.click("split:Wipe")
        editor.wait_for(lambda: editor.value("splitMode") == "A/B wipe", "the wipe")
        editor.click("split:|A - B|")
        editor.wait_for(lambda: editor.value("splitMode") == "difference |A - B|", "the difference")
        # The first frame's overlay still shows the last statistics; the heat map's own follow.
        diff = editor.wait_for(lambda: (editor.value("splitDiff") or "0").split()[0] != "0" and
                               editor.value("splitDiff"), "a difference between A and B").split()
        check("%s: face against vertex normals differ (max %s/255, mean %s)" % (size, diff[0], diff[1]),
              int(diff[0]) > 0 and float(diff[1]) > 0.0)
        time.sleep(0.4)
        heat = editor.grab("difference_%s.png" % size)
        check("%s: the heat map differs from the side-by-side picture" % size, differing(side, heat, box) > 500)

        # The wipe, dragged from the middle to a quarter.
        editor.click("split:Wipe")
        editor.wait_for(lambda: editor.value("splitMode") == "A/B wipe", "the wipe again")
        time.sleep(1.0)  # the frame that draws both sides whole is on screen before the drag
        y = int(vy + vh / 2)
        for attempt in range(2):
            editor.xdo("mousemove", mid, y)
            time.sleep(0.4)
            editor.xdo("mousedown", 1)
            time.sleep(0.2)
            for k in range(1, 11):
                editor.xdo("mousemove", int(mid - k * vw / 40), y)
                time.sleep(0.03)
            editor.xdo("mouseup", 1)
            time.sleep(0.8)  # every move and the release taken
            wipe = float(editor.value("splitWipe"))
            if wipe != 0.5:
                break
            print("note  %s: the first press on the divider did not grab it; once more" % size, flush=True)
        check("%s: the wipe follows the drag (%.3f)" % (size, wipe), abs(wipe - 0.25) < 0.03)
        time.sleep(0.4)
        wiped = editor.grab("wipe_%s.png" % size)
        qx = int(vx + wipe * vw)
        check("%s: the divider is drawn where it was dropped" % size,
              any(white_column(wiped, x, int(vy + 40), int(vy + vh - 60)) for x in range(qx - 2, qx + 3)))

        # The sweep: playing moves the light, pausing stops it.
        editor.click("split:Off")
        editor.click("sweepPlay")
        editor.wait_for(lambda: editor.value("sweepPlaying") == "1", "the sweep to play")
        a = editor.grab("sweep_a_%s.png" % size)
        _, moving = poll_grab(editor, "sweep_b_%s.png" % size, lambda sh: differing(a, sh, box) > 200, timeout=30)
        check("%s: the playing sweep changes the picture" % size, moving)
        editor.click("sweepPlay")
        editor.wait_for(lambda: editor.value("sweepPlaying") == "0", "the sweep to pause")
        time.sleep(0.5)
        c = editor.grab("sweep_c_%s.png" % size)
        time.sleep(0.6)
        d = editor.grab("sweep_d_%s.png" % size)
        check("%s: paused, the picture holds still" % size, differing(c, d, box) == 0)

        # Exporting the sweep: 13 frames at the viewport's size and the contact sheet.
        editor.click("sweepExport")
        sheet = os.path.join(shots, "pyramid_sweep_sheet.png")
        editor.wait_for(lambda: os.path.exists(sheet), "the contact sheet", timeout=60)
        frames = sorted(glob.glob(os.path.join(shots, "pyramid_sweep_[0-9]*.png")))
        check("%s: 13 numbered frames" % size,
              [os.path.basename(f) for f in frames] == ["pyramid_sweep_%03d.png" % i for i in range(13)])
        fw, fh = png.size(frames[0])
        check("%s: frames at the viewport's size (%dx%d)" % (size, fw, fh), (fw, fh) == (int(vw), int(vh)))
        tw = min(fw, 256)
        th = max(1, int(round(tw * fh / fw)))
        want = (4 + 4 * (tw + 4), 4 + 4 * (th + 14 + 4))
        check("%s: the sheet is 4x4 cells (%s, expected %s)" % (size, png.size(sheet), want), png.size(sheet) == want)
        sweep_frames(frames, size, check)
        check("%s: the editor is still running" % size, editor.alive())
    finally:
        if editor:
            editor.stop()
        display.close()


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    lightlab, out = sys.argv[1], fresh_dir(sys.argv[2])
    checks = Checks()

    def check(what, cond):
        return checks(cond, what)

    for size in ("1600x1000", "1024x700"):
        try:
            session(lightlab, out, size, check)
        except Exception as e:  # a timeout or a dead editor is a failure, with what it said
            import traceback
            traceback.print_exc()
            check("%s: %s" % (size, e), False)
    return checks.result()


if __name__ == "__main__":
    sys.exit(main())
