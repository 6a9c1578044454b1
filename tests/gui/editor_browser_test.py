#!/usr/bin/env python3
"""The file browser, the UI scale and pinned probes in the real editor (Xvfb + xdotool).

Ctrl+= / Ctrl+- / Ctrl+0 change the UI scale (the font grows, the factor is kept in ui.json and read back
by the next run); Shift+click pins probes whose marks are drawn and whose cosines follow the light, and
one is removed by its button; Ctrl+O's browser lists a folder (folders first, hidden and unmatched files
left out), goes into a folder and up again by double-click and button, and opens a model by double-click.

usage: editor_browser_test.py LIGHTLAB OUTPUT_DIR
"""
import json
import os
import shutil
import sys
import time

from gui_harness import Checks, Display, Editor, fresh_dir

check = Checks()
FIXTURES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures")
MARK_GREEN = (120, 255, 160)


def double_click(ed, name):
    rect = ed.wait_for(lambda: ed.item(name)["rect"], name + " in the UI map")
    ed.xdo("mousemove", int((rect[0] + rect[2]) / 2), int((rect[1] + rect[3]) / 2))
    time.sleep(0.1)
    ed.xdo("click", "--repeat", "2", "--delay", "60", 1)


def shift_click(ed, x, y):
    ed.xdo("mousemove", x, y)
    time.sleep(0.15)
    ed.xdo("keydown", "shift", "click", 1, "keyup", "shift")
    time.sleep(0.2)


def green_near(screen, x, y, radius=14):
    for yy in range(y - radius, y + radius + 1):
        for xx in range(x - radius, x + radius + 1):
            r, g, b = screen.px(xx, yy)
            if abs(r - MARK_GREEN[0]) < 30 and g > 220 and abs(b - MARK_GREEN[2]) < 30:
                return True
    return False


def ui_scale_part(ed, out_dir):
    def field_height():
        r = ed.item("##dx")["rect"]
        return r[3] - r[1]

    base = ed.wait_for(field_height, "the light's X field")
    ed.xdo("key", "ctrl+equal")
    ed.wait_for(lambda: ed.value("uiScale").startswith("1.125"), "the scale after Ctrl+=")
    ed.xdo("key", "ctrl+equal")
    ed.wait_for(lambda: ed.value("uiScale").startswith("1.25"), "the scale after a second Ctrl+=")
    try:  # the font is rebuilt the frame after the key: wait for it rather than read one frame early
        grown = ed.wait_for(lambda: field_height() if field_height() >= base * 1.12 else None, "the field to grow",
                            timeout=5)
    except RuntimeError:
        grown = field_height()
    check(grown >= base * 1.12, "Ctrl+= twice: the fields grow with the font (%d -> %d pixels)" % (base, grown))
    saved = json.load(open(os.path.join(out_dir, "config", "lightlab", "ui.json")))
    check(saved.get("uiScale") == 1.25, "the scale is kept in ui.json (%s)" % saved)
    ed.xdo("key", "ctrl+minus")
    ed.wait_for(lambda: ed.value("uiScale").startswith("1.125"), "the scale after Ctrl+-")
    check(True, "Ctrl+- steps back down")


def pins_part(ed):
    ed.xdo("key", "p")
    ed.wait_for(lambda: ed.value("pins") is not None, "the probe window")
    points = [(420, 560), (520, 450)]
    for x, y in points:
        shift_click(ed, x, y)
    listed = ed.wait_for(lambda: ed.value("pins") if ed.value("pins").count("cos =") == 2 else None, "two pins")
    check(listed.startswith("1  cos =") and "\n2  cos =" in listed, "two Shift+clicks pin probes 1 and 2: " +
          listed.replace("\n", " | "))
    ed.xdo("mousemove", 800, 120)  # off the model: the hover ring leaves the marks alone
    time.sleep(0.5)
    screen = ed.grab("pins.png")
    check(all(green_near(screen, x, y) for x, y in points), "each pin is marked on the image where it was clicked")
    ed.xdo("key", "Right")  # the light turns by 15 degrees
    moved = ed.wait_for(lambda: ed.value("pins") if ed.value("pins") != listed else None, "the pins' cosines to move")
    check(moved.count("cos =") == 2, "the pins' cosines follow the light: " + moved.replace("\n", " | "))
    ed.click("unpin:1")
    left = ed.wait_for(lambda: ed.value("pins") if ed.value("pins").count("cos =") == 1 else None, "one pin left")
    check(left.startswith("2  "), "removing pin 1 leaves pin 2 with its number: " + left.strip())
    ed.xdo("key", "p")


def browser_part(ed, out_dir):
    models = os.path.join(out_dir, "models")
    os.makedirs(os.path.join(models, "sub"))
    shutil.copy(os.path.join(FIXTURES, "mirrored_node.gltf"), models)
    shutil.copy(os.path.join(FIXTURES, "triangle.bin"), models)
    for name in ("notes.txt", ".hidden.glb"):
        open(os.path.join(models, name), "w").write("x")

    ed.xdo("key", "ctrl+o")
    folder = ed.wait_for(lambda: ed.value("browserFolder"), "the browser's folder")
    check(folder == out_dir, "Ctrl+O: the browser starts in the working folder, in full (%s)" % folder)
    double_click(ed, "entry:models")
    ed.wait_for(lambda: ed.value("browserFolder") == models, "the models folder")
    items = ed.map()["items"]
    listed = sorted(k[len("entry:"):] for k in items if k.startswith("entry:"))
    check(listed == ["mirrored_node.gltf", "sub"], "the folder lists its subfolder and the glTF only: %s" % listed)
    check(items["entry:sub"]["rect"][1] < items["entry:mirrored_node.gltf"]["rect"][1], "folders come first")
    ed.click("browser:up")
    ed.wait_for(lambda: ed.value("browserFolder") == out_dir, "the parent folder")
    check(True, "Up goes to the parent folder")
    double_click(ed, "entry:models")
    ed.wait_for(lambda: ed.value("browserFolder") == models, "the models folder again")
    want = "Opened " + os.path.join(models, "mirrored_node.gltf")
    opened = lambda: (ed.value("message") or "").startswith(want)  # noqa: E731
    time.sleep(0.5)  # past ImGui's double-click time since the folder's double-click
    double_click(ed, "entry:mirrored_node.gltf")
    try:
        ed.wait_for(opened, "the model to open", timeout=5)
    except RuntimeError:
        # Once more: seen under load in the full suite, where the two clicks can land a frame apart
        # too many for ImGui to call them a double-click; a browser that never opens fails here.
        double_click(ed, "entry:mirrored_node.gltf")
        ed.wait_for(opened, "the model to open")
    check(True, "double-clicking the glTF opens it: " + want)


def main():
    lightlab, out_dir = os.path.abspath(sys.argv[1]), fresh_dir(os.path.abspath(sys.argv[2]))
    display = Display(out_dir)
    ed = None
    try:
        ed = Editor(lightlab, display, out_dir, ["builtin:pyramid"])
        ui_scale_part(ed, out_dir)
        ed.xdo("key", "ctrl+0")
        ed.wait_for(lambda: ed.value("uiScale").startswith("1.0"), "the scale after Ctrl+0")
        pins_part(ed)
        browser_part(ed, out_dir)
        check(ed.stop() == 0, "the editor exits cleanly")
        # The next run starts at the kept scale.
        with open(os.path.join(out_dir, "config", "lightlab", "ui.json"), "w") as f:
            json.dump({"uiScale": 1.5}, f)
        ed = Editor(lightlab, display, out_dir, ["builtin:pyramid"], name="rerun")
        check(ed.wait_for(lambda: ed.value("uiScale"), "the rerun's scale").startswith("1.5"),
              "a new run starts at the scale ui.json keeps")
        check(ed.stop() == 0, "the second run exits cleanly")
    except Exception as e:  # noqa: BLE001 (reported as a failure with the editor's output)
        check(False, "%s\n%s" % (e, ed.output() if ed else ""))
    finally:
        if ed:
            ed.stop(kill=True)
        display.close()
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
