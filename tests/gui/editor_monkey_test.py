#!/usr/bin/env python3
"""A seeded monkey: thousands of random X events into the real editor for a fixed time (keys with and
without held modifiers, typing, clicks on the panel and the viewport, drags with every button, the
wheel). The editor must stay alive throughout, and at the end the setup it saves must be JSON with no
NaN or infinity anywhere.

usage: editor_monkey_test.py LIGHTLAB OUTPUT_DIR [SECONDS] [SEED]
"""
import json
import math
import os
import random
import sys
import time

from gui_harness import Checks, Display, Editor, fresh_dir

check = Checks()
KEYS = list("aszxnwgvlpfh12345") + ["Left", "Right", "Up", "Down", "Escape", "Tab", "Return", "BackSpace", "F1",
                                    "Delete", "Home", "End", "space"]
CTRL_KEYS = list("zyoslea") + ["shift+z", "shift+s", "F12"]  # never Ctrl+Q: quitting is not a crash
W, H = 1280, 800


def actions(rng):
    """One random action as xdotool commands, and how many X input events it makes."""
    r = rng.random()
    x, y = rng.randrange(0, W), rng.randrange(22, H)  # below the menu bar: a menu's Quit is not a crash
    if r < 0.25:
        return ["key", "--delay", "0", rng.choice(KEYS)], 2
    if r < 0.32:
        return ["key", "--delay", "0", "ctrl+" + rng.choice(CTRL_KEYS)], 4
    if r < 0.38:
        mod = rng.choice(["shift", "ctrl"])
        return [rng.choice(["keydown", "keyup"]), mod], 1
    if r < 0.45:
        text = "x" + "".join(rng.choice("abcxyz0123.-_ABC:") for _ in range(rng.randrange(0, 11)))  # no leading -
        return ["type", "--delay", "0", text], 2 * len(text)
    if r < 0.60:
        return ["mousemove", x, y], 1
    if r < 0.72:
        return ["mousemove", x, y, "click", rng.choice([1, 1, 1, 2, 3])], 3
    if r < 0.80:
        return ["mousemove", x, y, "click", rng.choice([4, 5])], 3
    # A drag: down, a few moves, up.
    b = rng.choice([1, 1, 2, 3])
    cmd = ["mousemove", x, y, "mousedown", b]
    for _ in range(rng.randrange(2, 8)):
        x = min(W - 1, max(0, x + rng.randrange(-80, 81)))
        y = min(H - 1, max(22, y + rng.randrange(-80, 81)))
        cmd += ["mousemove", x, y]
    return cmd + ["mouseup", b], len(cmd) // 3 + 2


def finite(value, path="setup"):
    if isinstance(value, dict):
        return all(finite(v, path + "." + k) for k, v in value.items())
    if isinstance(value, list):
        return all(finite(v, "%s[%d]" % (path, i)) for i, v in enumerate(value))
    if isinstance(value, float) and not math.isfinite(value):
        print("not finite: %s = %r" % (path, value))
        return False
    return True


def main():
    lightlab, out_dir = os.path.abspath(sys.argv[1]), fresh_dir(os.path.abspath(sys.argv[2]))
    seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 60.0
    seed = int(sys.argv[4]) if len(sys.argv) > 4 else 20261215
    rng = random.Random(seed)
    display = Display(out_dir)
    ed = None
    try:
        setup_path = os.path.join(out_dir, "setup.json")
        with open(setup_path, "w") as f:
            json.dump({"light": {"ambientIntensity": 0.2}}, f)
        ed = Editor(lightlab, display, out_dir, ["builtin:torus", "--settings", setup_path, "--screenshot-dir",
                                                 os.path.join(out_dir, "shots")])
        events = commands = 0
        start = time.time()
        while time.time() - start < seconds and ed.alive():
            batch = []
            for _ in range(rng.randrange(5, 25)):
                cmd, n = actions(rng)
                batch += cmd
                events += n
                commands += 1
            try:
                ed.xdo(*batch, timeout=30)
            except Exception as e:  # noqa: BLE001 - xdotool itself failing is not the editor's fault
                print("xdotool: %s" % e)
        elapsed = time.time() - start
        print("monkey: seed %d, %d actions, about %d X input events in %.1f s" % (seed, commands, events, elapsed))
        check(ed.alive(), "the editor survives %d random events over %.0f s (seed %d)" % (events, elapsed, seed))
        check(events >= 2000, "the monkey sent thousands of events (%d)" % events)

        # Calm down: no button or modifier held, no dialog with a text field open.
        ed.xdo("keyup", "shift", "keyup", "ctrl", "mouseup", 1, "mouseup", 2, "mouseup", 3)
        for _ in range(3):
            ed.xdo("mousemove", 450, 700, "click", 1, "key", "Escape")
            time.sleep(0.3)
        # ImGui takes input a frame's share at a time, so the monkey outruns the editor: let it catch up
        # (every event is handled, none dropped), then save as the user would.
        t0 = time.time()
        ed.wait_for(lambda: ed.value("inputQueued") == "0", "the input queue to drain", timeout=400)
        print("the editor caught up with the queued input %.1f s after the monkey stopped" % (time.time() - t0))
        text = ed.save(setup_path, at=(450, 700), timeout=20)
        try:
            setup = json.loads(text, parse_constant=lambda c: float("nan"))
            parsed = True
        except ValueError:
            parsed, setup = False, None
        check(parsed, "the setup saved after the monkey parses as JSON")
        check(parsed and finite(setup), "no value in it is NaN or infinite")
        check("AddressSanitizer" not in ed.output() and "runtime error" not in ed.output(),
              "no sanitizer report in the editor's output")
    except Exception as e:  # noqa: BLE001 - any failure of the harness is a test failure
        check(False, "harness: %s" % e)
    finally:
        if ed:
            code = ed.stop()
            print("editor exit status %s; log tail:\n%s" % (code, "\n".join(ed.output().splitlines()[-20:])))
        display.close()
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
