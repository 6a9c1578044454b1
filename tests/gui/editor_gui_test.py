#!/usr/bin/env python3
"""The editor as a user meets it: the real `lightlab` in a real window under Xvfb, driven with xdotool.

It drags the light gizmo, presses the intensity hotkeys, toggles face/vertex normals, saves the light
setup (Ctrl+S back to the --settings file) and takes screenshots through the editor (F12) and through
the X server, then checks what changed. A failed open must leave the viewport's picture as it was, with
the error on the message line. The editor runs as a user starts it, without the test-only UI map the other
GUI tests read (gui_harness.py). What an idle editor costs is measured by tests/gui/editor_frames_bench.py;
editor_frames_test checks that it draws no frames.

usage: editor_gui_test.py LIGHTLAB [OUTPUT_DIR]
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

from gui_harness import SUN_RGB, TIMEOUT, VIEW_BOX, Checks, Display, Editor, differing, read_png

ERROR_RGB = (255, 128, 102)  # the message line's error colour, ImVec4(1.0, 0.5, 0.4) (app/editor_app.cpp)
# The viewport above the message line, which a failed open must leave as it was. Under 0.01% of it may
# differ by more than 8 levels in a channel (the picture is redrawn by the same renderer: none should).
SCENE_BOX = (VIEW_BOX[0], VIEW_BOX[1], VIEW_BOX[2], 720)
SCENE_TOLERANCE = (SCENE_BOX[2] - SCENE_BOX[0]) * (SCENE_BOX[3] - SCENE_BOX[1]) // 10000
MESSAGE_BOX = (VIEW_BOX[0], 720, VIEW_BOX[2], 798)  # the message line, over the viewport's foot


def poll_screens(grab, name, predicate, timeout):
    """Screenshots until `predicate(screen)` holds (the last one and True) or `timeout` runs out (False)."""
    deadline = time.time() + timeout
    while True:
        screen = grab(name)
        if predicate(screen):
            return screen, True
        if time.time() > deadline:
            return screen, False
        time.sleep(0.3)


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    lightlab = os.path.abspath(sys.argv[1])
    out_dir = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="lightlab_gui_")
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    shots = os.path.join(out_dir, "shots")
    settings_path = os.path.join(out_dir, "setup.json")
    # The light starts travelling away from the camera, so the sun handle sits at the sphere's centre.
    with open(settings_path, "w") as f:
        json.dump({"light": {"direction": [0.0, 0.0, -1.0], "ambientIntensity": 0.2,
                             "diffuseIntensity": 0.6}, "normals": {"mode": "vertex"}}, f)

    check = Checks()
    display = ed = None
    try:
        display = Display(out_dir)
        ed = Editor(lightlab, display, out_dir, ["builtin:pyramid", "--settings", settings_path, "--screenshot-dir",
                                                 shots], ui_map=False)
        print(ed.xdo("getwindowgeometry", ed.window).strip(), flush=True)
        time.sleep(1.0)
        xdo, grab = ed.xdo, ed.grab

        def settle():
            time.sleep(0.6)

        def saved():  # the pointer stays where the test left it
            return json.loads(ed.save(settings_path, at=None))

        xdo("mousemove", 300, 700)  # onto the window so keys go to it (no window manager)
        settle()

        s0 = grab("0_start.png")
        sun = s0.find(SUN_RGB, VIEW_BOX)
        if not check(sun is not None, "the sun handle is visible in the viewport"):
            sun = ((VIEW_BOX[0] + VIEW_BOX[2]) // 2, (VIEW_BOX[1] + 800) // 2)
        print("sun handle at %s" % (sun,), flush=True)
        start = saved()
        d0 = start["light"]["direction"]
        check(abs(d0[2] + 1.0) < 1e-4, "the --settings file was loaded (direction %s)" % d0)

        # --- drag the sun right and up: the light then comes from the upper right, so it travels
        # toward -X and downward.
        xdo("mousemove", sun[0], sun[1])
        time.sleep(0.3)
        xdo("mousedown", 1)
        time.sleep(0.2)
        for i in range(1, 21):
            xdo("mousemove", sun[0] + 7 * i, sun[1] - 4 * i)
            time.sleep(0.03)
        time.sleep(0.2)
        xdo("mouseup", 1)
        settle()
        dragged = saved()
        d1 = dragged["light"]["direction"]
        print("direction after the drag: %s" % d1, flush=True)
        check(d1[0] < -0.3, "dragging the sun right turned the light to travel toward -X (x = %.3f)" % d1[0])
        check(d1[1] < -0.15, "dragging the sun up turned the light to travel downward (y = %.3f)" % d1[1])
        check(abs(sum(c * c for c in d1) - 1.0) < 1e-3, "the dragged direction is unit length")
        s1 = grab("1_dragged.png")
        sun1 = s1.find(SUN_RGB, VIEW_BOX)
        check(sun1 is not None and sun1[0] > sun[0] + 60 and sun1[1] < sun[1] - 30,
              "the sun handle followed the mouse (%s -> %s)" % (sun, sun1))

        # Somewhere on the pyramid's lit front, away from the gizmo.
        cx = (VIEW_BOX[0] + VIEW_BOX[2]) // 2
        patch = (cx - 20, 560, cx + 20, 600)
        xdo("mousemove", 300, 760)
        settle()
        b_before = grab("2_before_keys.png").mean(*patch)

        # --- ambient up twice (a), diffuse down once (x).
        xdo("key", "a")
        time.sleep(0.15)
        xdo("key", "a")
        settle()
        b_ambient = grab("3_after_a.png").mean(*patch)
        xdo("key", "x")
        xdo("key", "x")
        xdo("key", "x")
        settle()
        b_diffuse = grab("4_after_x.png").mean(*patch)
        keys = saved()
        amb, dif = keys["light"]["ambientIntensity"], keys["light"]["diffuseIntensity"]
        check(abs(amb - 0.3) < 1e-4, "a pressed twice raised ambient 0.2 -> 0.3 (got %.4f)" % amb)
        check(abs(dif - 0.45) < 1e-4, "x pressed three times lowered diffuse 0.6 -> 0.45 (got %.4f)" % dif)
        check(b_ambient > b_before + 2, "the pixels brightened with ambient (%.1f -> %.1f)" % (b_before, b_ambient))
        check(b_diffuse < b_ambient - 2, "the pixels darkened with diffuse (%.1f -> %.1f)" % (b_ambient, b_diffuse))

        # --- undo the last diffuse step, one step per key press.
        xdo("key", "ctrl+z")
        settle()
        undone = saved()["light"]["diffuseIntensity"]
        check(abs(undone - 0.5) < 1e-4, "Ctrl+Z undid one diffuse step (0.45 -> %.4f)" % undone)

        # --- face / vertex normals: the shading of the pyramid changes.
        smooth = grab("5_vertex_normals.png")
        xdo("key", "n")
        settle()
        flat = grab("6_face_normals.png")
        changed = differing(smooth, flat, VIEW_BOX)
        check(changed > 2000, "switching to face normals changed %d viewport pixels" % changed)
        check(saved()["normals"]["mode"] == "face", "the saved setup says face normals")

        # --- screenshot through the editor.
        xdo("key", "F12")
        shot = os.path.join(shots, "pyramid_001.png")
        deadline = time.time() + TIMEOUT
        while not os.path.exists(shot) and time.time() < deadline:
            time.sleep(0.1)
        time.sleep(0.5)
        if check(os.path.exists(shot), "F12 wrote %s" % shot):
            w, h, ch, rows, text = read_png(shot)
            # 1280 less the 360-unit sidebar, 800 less the 19-pixel menu bar (13 px font, 3 px padding).
            check((w, h) == (920, 781), "the screenshot has the viewport's size, 920x781 (%dx%d)" % (w, h))
            meta = text.get("lightlab:settings")
            if check(meta is not None, "the screenshot carries the settings tEXt chunk"):
                m = json.loads(meta)
                check(m["normals"]["mode"] == "face" and abs(m["light"]["ambientIntensity"] - 0.3) < 1e-4,
                      "the screenshot's settings are the editor's")
        xdo("key", "F12")
        deadline = time.time() + TIMEOUT
        while not os.path.exists(os.path.join(shots, "pyramid_002.png")) and time.time() < deadline:
            time.sleep(0.1)
        check(os.path.exists(os.path.join(shots, "pyramid_002.png")), "a second F12 counts up to pyramid_002.png")

        # --- the light follows the camera when asked, and stays in the world otherwise.
        empty = (450, 720)  # below the pyramid, above the message line
        def orbit(dx):
            xdo("mousemove", empty[0], empty[1])
            time.sleep(0.2)
            xdo("mousedown", 1)
            for i in range(1, 11):
                xdo("mousemove", empty[0] + dx * i // 10, empty[1])
                time.sleep(0.03)
            xdo("mouseup", 1)
            settle()
        fixed_before = saved()["light"]["direction"]
        orbit(120)
        fixed_after = saved()
        check(max(abs(a - b) for a, b in zip(fixed_before, fixed_after["light"]["direction"])) < 1e-5,
              "orbiting leaves a world-fixed light alone")
        check(fixed_after["camera"]["eye"][0] < -0.5, "dragging right orbited the camera (eye x = %.2f)"
              % fixed_after["camera"]["eye"][0])
        xdo("key", "l")
        settle()
        orbit(-240)
        followed = saved()["light"]["direction"]
        check(max(abs(a - b) for a, b in zip(fixed_before, followed)) > 0.2,
              "with L on, orbiting carries the light along (%s -> %s)" % (fixed_before, followed))
        xdo("key", "l")
        settle()

        # --- a model that fails to load keeps the current scene and says why. The message line shows
        # the last save's note until it times out; the scene above it is compared.
        setup_before = saved()
        before = grab("7_before_failed_open.png")
        missing = os.path.join(out_dir, "missing.glb")
        xdo("key", "ctrl+o")
        settle()
        xdo("key", "ctrl+a")
        xdo("type", "--delay", "20", missing)
        xdo("key", "Return")
        # Polled: the editor takes the typed keys a frame's share at a time, slowly under the sanitizers.
        errors = lambda: [l for l in ed.output().splitlines() if "missing.glb" in l]  # noqa: E731
        deadline = time.time() + 60
        while not errors() and time.time() < deadline and ed.alive():
            time.sleep(0.2)
        lines = errors()
        check(lines == ["lightlab: error: %s: file not found (the current scene is kept)" % missing],
              "the failed open is one stderr line naming the file and the reason: %s" % lines)

        def one_error_line(sh):
            box = sh.bbox(ERROR_RGB, MESSAGE_BOX, tol=30)
            return box is not None and box[3] - box[1] <= 16 and box[2] - box[0] > 200

        # First, while the error shows (20 s from when stderr has it).
        shown, said = poll_screens(grab, "7_error_line.png", one_error_line, 30)
        check(said, "the message line shows the error: one line of text in the error colour (%s)"
              % (shown.bbox(ERROR_RGB, MESSAGE_BOX, tol=30),))
        # Then the picture, once the dialog has gone.
        kept, same = poll_screens(grab, "7_failed_open.png",
                                  lambda sh: differing(before, sh, SCENE_BOX) <= SCENE_TOLERANCE, 60)
        check(ed.alive(), "the editor keeps running after a failed open")
        check(same, "the failed open leaves the viewport's picture as it was (%d pixels differ, at most %d)"
              % (differing(before, kept, SCENE_BOX), SCENE_TOLERANCE))

        xdo("mousemove", 300, 700)
        settle()
        check(saved() == setup_before, "the setup survives the failed open (the saved file is unchanged)")

        grab("8_final.png")
        # --- quit cleanly: the layout persists.
        xdo("key", "ctrl+q")
        try:
            code = ed.proc.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            code = None
        check(code == 0, "Ctrl+Q quits with status 0 (got %s)" % code)
        ini = os.path.join(out_dir, "config", "lightlab", "imgui.ini")
        check(os.path.exists(ini), "the window layout was written to %s" % ini)
    except Exception as e:  # noqa: BLE001 - any failure of the harness is a test failure
        check(False, "harness: %r" % e)
    finally:
        if ed:
            ed.stop()
            print("editor log:\n" + ed.output(), flush=True)
        if display:
            display.close()
        print("screenshots in " + out_dir, flush=True)
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
