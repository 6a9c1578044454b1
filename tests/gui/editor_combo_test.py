#!/usr/bin/env python3
"""Every combo of the real editor opens when clicked: its popup is in ImGui's state (the UI map) and on
screen (pixels under the combo change). The Normals combo used to share its ID with the "Normals"
section header and never opened, so "file" normals could not be chosen again once left.

usage: editor_combo_test.py LIGHTLAB OUTPUT_DIR
"""
import json
import os
import sys
import time

from gui_harness import Checks, Display, Editor, differing, fresh_dir

check = Checks()
ROW = 17  # a popup row: ImGui's default 13 px font plus 4 px item spacing


def open_combo(ed, name, shot):
    rect = ed.wait_for(lambda: ed.item(name)["rect"], name)
    before = ed.grab(shot + "_shut.png")
    ed.click(name)
    try:
        ed.wait_for(lambda: ed.item(name)["open"], name + " open", timeout=3)
        opened = True
    except RuntimeError:
        opened = False
    time.sleep(0.3)
    after = ed.grab(shot + "_open.png")
    # The popup drops below the combo: the rows under it change.
    x0, y1 = int(rect[0]), int(rect[3])
    box = (x0, y1 + 2, min(x0 + 150, after.w), min(y1 + 2 + 2 * ROW, after.h))
    changed = differing(before, after, box)
    check(opened, "%s: clicking opens its popup" % name)
    check(changed > 200, "%s: the popup is on screen (%d pixels changed under the combo)" % (name, changed))
    return rect


def main():
    lightlab, out_dir = os.path.abspath(sys.argv[1]), fresh_dir(os.path.abspath(sys.argv[2]))
    setup = os.path.join(out_dir, "setup.json")
    with open(setup, "w") as f:
        json.dump({"normals": {"mode": "vertex"}}, f)
    display = Display(out_dir)
    ed = None
    try:
        ed = Editor(lightlab, display, out_dir, ["builtin:pyramid", "--settings", setup])

        def saved_mode():
            return json.loads(ed.save(setup))["normals"]["mode"]

        def wheel(notches, button):
            # Over the panel's scrolling sections (the Accuracy block below them stays put).
            rect = ed.item("Normals##mode")["rect"]
            ed.xdo("mousemove", int(rect[0]) + 20, 200)
            for _ in range(notches):
                ed.xdo("click", button)
                time.sleep(0.05)
            time.sleep(0.3)

        for i, name in enumerate(["Normals##mode", "Weighting", "Normal matrix", "View", "MSAA"]):
            if name == "MSAA":
                wheel(6, 5)  # the sections scroll: bring the lowest combo into view first
            open_combo(ed, name, "combo%d" % i)
            ed.click(name)  # a second click shuts it (Escape needs ImGui's keyboard navigation)
            ed.wait_for(lambda: not ed.item(name)["open"], name + " shut")
        wheel(12, 4)  # and back to the top for the Normals combo

        # Normals: leave "file" for "face", then choose "file" again (rows: file, face, vertex).
        for row, mode in ((1, "face"), (0, "file"), (2, "vertex"), (0, "file")):
            rect = open_combo(ed, "Normals##mode", "normals_" + mode)
            ed.xdo("mousemove", int(rect[0]) + 30, int(rect[3]) + 10 + row * ROW)
            time.sleep(0.1)
            ed.xdo("click", 1)
            time.sleep(0.3)
            got = saved_mode()
            check(got == mode, "Normals: choosing row %d gives %s normals (saved: %s)" % (row, mode, got))

        # The screenshot options' combo.
        ed.xdo("key", "ctrl+F12")
        open_combo(ed, "Normal arrows", "combo_arrows")
        ed.click("Normal arrows")
        check(ed.alive(), "the editor is alive at the end")
    except Exception as e:  # noqa: BLE001 - any failure of the harness is a test failure
        check(False, "harness: %s" % e)
    finally:
        if ed:
            ed.stop()
        display.close()
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
