#!/usr/bin/env python3
"""No lost work: the real editor is killed with SIGKILL after an edit; the next start offers the edit
back in a modal (what and when), Restore applies it as an undoable edit, Discard forgets it, and a
normal exit leaves nothing to offer.

usage: editor_recovery_test.py LIGHTLAB OUTPUT_DIR
"""
import glob
import json
import os
import sys
import time

from gui_harness import Checks, Display, Editor, fresh_dir

check = Checks()


def main():
    lightlab, out_dir = os.path.abspath(sys.argv[1]), fresh_dir(os.path.abspath(sys.argv[2]))
    setup = os.path.join(out_dir, "setup.json")
    with open(setup, "w") as f:
        json.dump({"light": {"ambientIntensity": 0.2, "diffuseIntensity": 0.6}}, f)
    args = ["builtin:pyramid", "--settings", setup]
    config = os.path.join(out_dir, "config", "lightlab")
    display = Display(out_dir)
    ed = None

    def saved(ed):
        return json.loads(ed.save(setup))["light"]

    def autosaved(ambient):
        files = glob.glob(os.path.join(config, "autosave-*.json"))
        return files and abs(json.load(open(files[0]))["light"]["ambientIntensity"] - ambient) < 1e-4

    try:
        # An edit, autosaved as soon as it is finished, then SIGKILL: no destructor runs.
        ed = Editor(lightlab, display, out_dir, args, name="first")
        check(ed.value("restoreOffer") is None, "a first start offers nothing")
        ed.xdo("key", "a")
        ed.xdo("key", "a")
        ed.wait_for(lambda: autosaved(0.3), "the autosave of ambient 0.3")
        check(True, "each finished edit is autosaved in $XDG_CONFIG_HOME/lightlab")
        ed.stop(kill=True)

        ed = Editor(lightlab, display, out_dir, args, name="second")
        offer = ed.wait_for(lambda: ed.value("restoreOffer"), "the restore offer", timeout=10)
        check("ambient 0.300" in offer, "after kill -9 the restore offer appears and says what: %r" % offer)
        time.sleep(0.5)
        ed.grab("restore_modal.png")
        ed.click("restore")
        ed.wait_for(lambda: (ed.value("message") or "").startswith("Restored"), "the restore")
        check(abs(saved(ed)["ambientIntensity"] - 0.3) < 1e-4, "Restore brings the killed session's edit back")
        ed.xdo("key", "ctrl+z")
        time.sleep(0.5)
        check(abs(saved(ed)["ambientIntensity"] - 0.2) < 1e-4, "the restore is one undoable edit (Ctrl+Z)")
        ed.xdo("key", "ctrl+q")
        check(ed.proc.wait(timeout=20) == 0, "the editor quits normally")
        check(not glob.glob(os.path.join(config, "autosave-*")) and not glob.glob(os.path.join(config, "running-*")),
              "a normal exit leaves no autosave or marker behind")

        ed = Editor(lightlab, display, out_dir, args, name="third")
        time.sleep(1.0)
        check(ed.value("restoreOffer") is None, "after a normal exit nothing is offered")
        ed.xdo("key", "x")
        ed.wait_for(lambda: glob.glob(os.path.join(config, "autosave-*.json")), "an autosave")
        ed.stop(kill=True)

        ed = Editor(lightlab, display, out_dir, args, name="fourth")
        ed.wait_for(lambda: ed.value("restoreOffer"), "the second restore offer", timeout=10)
        ed.click("discard")
        ed.wait_for(lambda: ed.value("restoreOffer") is None, "the offer to go")
        check(abs(saved(ed)["diffuseIntensity"] - 0.6) < 1e-4, "Discard leaves the setup as it was loaded")
        ed.stop()

        ed = Editor(lightlab, display, out_dir, args, name="fifth")
        time.sleep(1.0)
        check(ed.value("restoreOffer") is None, "a discarded offer is not made again")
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
