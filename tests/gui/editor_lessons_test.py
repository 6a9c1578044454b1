"""The classroom tools in the real editor under Xvfb: load a lesson preset, switch the split view's modes,
drag the A/B wipe, play and pause the light sweep, export a sweep (the files and their sizes), and take a
screenshot of the split view as shown; at 1600x1000 and at 1024x700 (where the sidebar scrolls).
usage: editor_lessons_test.py LIGHTLAB OUT_DIR"""
import glob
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


def white_column(screen, x, y0, y1):
    return all(min(screen.px(x, y)) > 200 for y in range(y0, y1, 7))


def session(lightlab, out, size, check):
    shots = fresh_dir(os.path.join(out, "shots_" + size))
    display = Display(out, size)
    editor = None
    try:
        editor = Editor(lightlab, display, out, size, shots)
        vx, vy, vw, vh = editor.viewport()
        box = (int(vx) + 4, int(vy) + 40, int(vx + vw) - 4, int(vy + vh) - 60)  # under the labels, over the message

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

        # Loading the lesson was one undoable edit: one undo takes all of its settings back, redo brings
        # back exactly the lesson's picture.
        editor.xdo("mousemove", int(vx + vw / 4), int(vy + vh / 2))
        time.sleep(0.2)
        editor.xdo("key", "ctrl+z")
        time.sleep(0.6)
        undone = editor.grab("undone_%s.png" % size)
        check("%s: one undo takes the lesson's settings back" % size, differing(side, undone, box) > 500)
        editor.xdo("key", "ctrl+shift+z")
        time.sleep(0.6)
        redone = editor.grab("redone_%s.png" % size)
        check("%s: redo gives the lesson's picture again" % size, differing(side, redone, box) == 0)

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
        time.sleep(0.8)
        b = editor.grab("sweep_b_%s.png" % size)
        check("%s: the playing sweep changes the picture" % size, differing(a, b, box) > 200)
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
