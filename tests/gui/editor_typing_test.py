#!/usr/bin/env python3
"""Machine-speed typing into every text field of the real editor (Xvfb + xdotool, `type --delay 0`).

Each field gets 200 characters (upper case and shifted symbols included, so Shift goes down and up
between letters faster than a frame) after a fast Ctrl+A, and must hold exactly them: a lost tap, an
appended old value or a crash (ImGui 1.86 asserts when a modifier changes within a frame) fails it.
Also: the zero-direction error leaves the screen once the light has moved.

usage: editor_typing_test.py LIGHTLAB OUTPUT_DIR
"""
import json
import os
import sys
import time

from gui_harness import Checks, Display, Editor, fresh_dir

check = Checks()
FILLER = "ABC:_Xyz-0123+=.Qw_Er:Ty"  # letters, digits, shifted and unshifted symbols


def text_of(length, prefix, suffix=""):
    body = (FILLER * (length // len(FILLER) + 1))[:length - len(prefix) - len(suffix)]
    return prefix + body + suffix


def type_into_active(ed, field, text, what):
    """Ctrl+A then `text` at full speed into the field the map names, which must be active."""
    ed.wait_for(lambda: ed.item(field)["active"], field + " active")
    ed.xdo("key", "--delay", "0", "ctrl+a")
    t0 = time.time()
    ed.xdo("type", "--delay", "0", text, timeout=120)
    held = ed.wait_for(lambda: ed.item(field).get("text") if ed.item(field).get("text") == text else None,
                       "the typed text in " + field, timeout=60) if ed.alive() else None
    check(ed.alive(), "%s: the editor survives %d characters at full speed" % (what, len(text)))
    check(held == text, "%s: the field holds exactly the %d characters typed (%.1f s)" % (what, len(text),
                                                                                           time.time() - t0))


def main():
    lightlab, out_dir = os.path.abspath(sys.argv[1]), fresh_dir(os.path.abspath(sys.argv[2]))
    display = Display(out_dir)
    ed = None
    try:
        ed = Editor(lightlab, display, out_dir, ["builtin:pyramid"])

        # The reproduction: Ctrl+O, then a short burst with Shift changes between frames.
        ed.xdo("key", "ctrl+o")
        ed.wait_for(lambda: ed.item("path")["active"], "the Open dialog's field")
        ed.xdo("type", "--delay", "0", "ABC:_X")
        time.sleep(1.0)
        check(ed.alive(), "Ctrl+O then `type ABC:_X` at full speed: the editor lives")
        ed.xdo("key", "Escape")
        time.sleep(0.3)

        # Open: a missing model, reported by name on stderr.
        missing = text_of(200, out_dir + "/", ".glb")
        ed.xdo("key", "ctrl+o")
        type_into_active(ed, "path", missing, "Open")
        ed.xdo("key", "Return")
        ed.wait_for(lambda: missing in ed.output(), "the failed open's message")
        check(True, "Open: the typed path reached the loader (its error names it)")

        # Save as: the setup lands at exactly the typed name and is JSON.
        setup = text_of(200, out_dir + "/", ".json")
        ed.xdo("key", "ctrl+shift+s")
        type_into_active(ed, "path", setup, "Save as")
        ed.xdo("key", "Return")
        ed.wait_for(lambda: os.path.exists(setup), "the saved setup")
        check("light" in json.load(open(setup)), "Save as: the file at the typed path is a light setup")

        # Load: the same path, typed again.
        ed.xdo("key", "ctrl+l")
        type_into_active(ed, "path", setup, "Load")
        ed.xdo("key", "Return")
        ed.wait_for(lambda: (ed.value("message") or "").startswith("Loaded light setup " + setup), "the load")
        check(True, "Load: the setup at the typed path was loaded")

        # Export.
        exported = text_of(200, out_dir + "/", ".glb")
        ed.xdo("key", "ctrl+e")
        type_into_active(ed, "path", exported, "Export")
        ed.xdo("key", "Return")
        ed.wait_for(lambda: os.path.exists(exported) and os.path.getsize(exported) > 100, "the export")
        check(True, "Export: the glTF is at the typed path")

        # Screenshot options: the folder field, then F12 writes into it.
        folder = text_of(200, out_dir + "/")
        ed.xdo("key", "ctrl+F12")
        ed.click("shotFolder")
        type_into_active(ed, "shotFolder", folder, "Screenshot folder")
        ed.xdo("key", "Return")
        time.sleep(0.3)
        ed.xdo("key", "F12")
        shot = os.path.join(folder, "pyramid_001.png")
        ed.wait_for(lambda: os.path.exists(shot), "the screenshot in the typed folder")
        check(True, "Screenshot: F12 wrote into the typed folder")
        ed.xdo("key", "Escape")

        # The light's typed fields (X, Y, Z): ImGui's number fields hold 63 characters, so 200 digits
        # must leave exactly the first 63.
        digits = ("1234567890" * 20)[:200]
        for field in ("##dx", "##dy", "##dz"):
            ed.click(field)
            ed.wait_for(lambda: ed.item(field)["active"], field + " active")
            ed.xdo("key", "--delay", "0", "ctrl+a")
            ed.xdo("type", "--delay", "0", digits, timeout=120)
            want = digits[:63]
            held = ed.wait_for(lambda: ed.item(field).get("text") == want, field + "'s text", timeout=60)
            check(ed.alive() and held, "%s: 200 digits at full speed leave the field's 63 (the editor lives)" % field)
            ed.xdo("key", "Escape")  # reverts the field
            time.sleep(0.2)

        # A zero direction is refused with a message, which goes once the light has moved.
        for field in ("##dx", "##dy", "##dz"):
            ed.click(field)
            ed.wait_for(lambda: ed.item(field)["active"], field + " active")
            ed.xdo("key", "--delay", "0", "ctrl+a")
            ed.xdo("type", "--delay", "0", "0")
            ed.xdo("key", "Return")
            time.sleep(0.2)
        refused = ed.wait_for(lambda: ed.value("lightMessage"), "the zero-direction message", timeout=5)
        check("no direction" in (refused or ""), "typing (0, 0, 0) shows the refusal: %r" % refused)
        ed.xdo("mousemove", 300, 700)
        ed.xdo("key", "Right")  # turns the light 15 degrees
        gone = ed.wait_for(lambda: ed.value("lightMessage") == "", "the message to go", timeout=5)
        check(gone, "the refusal leaves the screen once the light has moved")
        ed.grab("typing_final.png")
        check(ed.alive(), "the editor is alive at the end")
    except Exception as e:  # noqa: BLE001 - any failure of the harness is a test failure
        check(False, "harness: %s" % e)
    finally:
        if ed:
            ed.stop()
            print("editor log (last lines):\n" + "\n".join(ed.output().splitlines()[-15:]))
        display.close()
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
