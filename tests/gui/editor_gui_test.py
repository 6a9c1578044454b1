#!/usr/bin/env python3
"""The editor as a user meets it: the real `lightlab` in a real window under Xvfb, driven with xdotool.

It drags the light gizmo, presses the intensity hotkeys, toggles face/vertex normals, saves the light
setup (Ctrl+S back to the --settings file) and takes screenshots through the editor (F12) and through
the X server, then checks what changed. It also measures the CPU an idle editor uses.

usage: editor_gui_test.py LIGHTLAB [OUTPUT_DIR]
"""
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

TIMEOUT = 20.0  # seconds for any single wait
SUN_RGB = (255, 200, 40)  # the gizmo's sun handle (ui/gizmo.hpp kSunHandleColor)
failures = []


def log(msg):
    print(msg, flush=True)


def check(cond, what):
    log(("ok    " if cond else "FAIL  ") + what)
    if not cond:
        failures.append(what)
    return cond


def run(cmd, timeout=TIMEOUT, **kw):
    return subprocess.run(cmd, timeout=timeout, check=True, capture_output=True, text=True, **kw)


def read_png(path):
    """Decodes an 8-bit, non-interlaced RGB/RGBA/grey PNG into (width, height, channels, rows)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path + ": not a PNG"
    pos, idat, text = 8, b"", {}
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"tEXt":
            key, _, value = body.partition(b"\0")
            text[key.decode("latin-1")] = value.decode("latin-1")
        pos += 12 + n
    assert depth == 8 and interlace == 0, path + ": unsupported PNG layout"
    ch = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    raw = zlib.decompress(idat)
    stride = w * ch
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - ch] if x >= ch else 0
            b = prev[x]
            c = prev[x - ch] if x >= ch else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, ch, rows, text


class Screen:
    def __init__(self, path):
        self.w, self.h, self.ch, self.rows, _ = read_png(path)

    def px(self, x, y):
        r = self.rows[y]
        return tuple(r[x * self.ch:x * self.ch + 3])

    def mean(self, x0, y0, x1, y1):
        total, n = 0, 0
        for y in range(y0, y1):
            for x in range(x0, x1):
                total += sum(self.px(x, y))
                n += 3
        return total / max(n, 1)

    def find(self, rgb, box, tol=10):
        xs, ys = [], []
        x0, y0, x1, y1 = box
        for y in range(y0, y1):
            for x in range(x0, x1):
                p = self.px(x, y)
                if all(abs(p[i] - rgb[i]) <= tol for i in range(3)):
                    xs.append(x)
                    ys.append(y)
        if len(xs) < 10:
            return None
        return sum(xs) // len(xs), sum(ys) // len(ys)


def differing(a, b, box, tol=8):
    x0, y0, x1, y1 = box
    n = 0
    for y in range(y0, y1):
        for x in range(x0, x1):
            if max(abs(p - q) for p, q in zip(a.px(x, y), b.px(x, y))) > tol:
                n += 1
    return n


def free_display():
    for n in range(90, 200):
        if not os.path.exists("/tmp/.X%d-lock" % n) and not os.path.exists("/tmp/.X11-unix/X%d" % n):
            return n
    raise RuntimeError("no free X display number")


def cpu_ticks(pid):
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])  # utime + stime (fields 14 and 15)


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

    display = free_display()
    env = dict(os.environ, DISPLAY=":%d" % display, XDG_CONFIG_HOME=os.path.join(out_dir, "config"))
    # Under AddressSanitizer, leak checking is off for the GL editor process only, as in gui_harness.py:
    # Mesa's driver leaks at exit cannot be told from LightLab's. The unit tests keep it.
    if os.environ.get("LIGHTLAB_GUI_LSAN") != "1":
        env["ASAN_OPTIONS"] = (os.environ.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    procs = []
    try:
        xvfb = subprocess.Popen(["Xvfb", ":%d" % display, "-screen", "0", "1400x900x24", "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=open(os.path.join(out_dir, "xvfb.log"), "w"))
        procs.append(xvfb)
        deadline = time.time() + TIMEOUT
        while not os.path.exists("/tmp/.X11-unix/X%d" % display):
            if time.time() > deadline or xvfb.poll() is not None:
                raise RuntimeError("Xvfb did not start")
            time.sleep(0.1)

        editor_log = open(os.path.join(out_dir, "editor.log"), "w")
        editor = subprocess.Popen([lightlab, "builtin:pyramid", "--settings", settings_path, "--size", "1280x800",
                                   "--screenshot-dir", shots], env=env, cwd=out_dir, stdout=editor_log,
                                  stderr=subprocess.STDOUT)
        procs.append(editor)
        wid = run(["xdotool", "search", "--sync", "--name", "LightLab"], env=env).stdout.split()[0]
        geo = run(["xdotool", "getwindowgeometry", wid], env=env).stdout
        log(geo.strip())
        time.sleep(1.0)

        def xdo(*args):
            run(["xdotool"] + [str(a) for a in args], env=env)

        def grab(name):
            path = os.path.join(out_dir, name)
            run(["import", "-window", "root", path], env=env)
            return Screen(path)

        def settle():
            time.sleep(0.6)

        def saved():
            before = os.path.getmtime(settings_path)
            xdo("key", "ctrl+s")
            deadline = time.time() + TIMEOUT
            while os.path.getmtime(settings_path) == before and time.time() < deadline:
                time.sleep(0.1)
            return json.load(open(settings_path))

        # The viewport: left of the sidebar (about 360 px), under the menu bar.
        view_box = (10, 30, 1280 - 380, 790)
        xdo("mousemove", 300, 700)  # onto the window so keys go to it (no window manager)
        settle()

        # --- idle CPU: nothing moves, nothing should be drawn.
        hz = os.sysconf("SC_CLK_TCK")
        t0, c0 = time.time(), cpu_ticks(editor.pid)
        time.sleep(5.0)
        used = (cpu_ticks(editor.pid) - c0) / hz / (time.time() - t0)
        check(used < 0.05, "idle editor uses %.2f%% of one core over 5 s (limit 5%%)" % (100 * used))

        s0 = grab("0_start.png")
        sun = s0.find(SUN_RGB, view_box)
        if not check(sun is not None, "the sun handle is visible in the viewport"):
            sun = ((view_box[0] + view_box[2]) // 2, (view_box[1] + 800) // 2)
        log("sun handle at %s" % (sun,))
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
        log("direction after the drag: %s" % d1)
        check(d1[0] < -0.3, "dragging the sun right turned the light to travel toward -X (x = %.3f)" % d1[0])
        check(d1[1] < -0.15, "dragging the sun up turned the light to travel downward (y = %.3f)" % d1[1])
        check(abs(sum(c * c for c in d1) - 1.0) < 1e-3, "the dragged direction is unit length")
        s1 = grab("1_dragged.png")
        sun1 = s1.find(SUN_RGB, view_box)
        check(sun1 is not None and sun1[0] > sun[0] + 60 and sun1[1] < sun[1] - 30,
              "the sun handle followed the mouse (%s -> %s)" % (sun, sun1))

        # Somewhere on the pyramid's lit front, away from the gizmo.
        cx = (view_box[0] + view_box[2]) // 2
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
        changed = differing(smooth, flat, view_box)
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
            check(w > 600 and h > 600, "the screenshot has the viewport's size (%dx%d)" % (w, h))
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

        # --- a model that fails to load keeps the current scene and says why.
        xdo("key", "ctrl+o")
        settle()
        xdo("key", "ctrl+a")
        xdo("type", "--delay", "20", os.path.join(out_dir, "missing.glb"))
        xdo("key", "Return")
        settle()
        grab("7_failed_open.png")
        editor_log.flush()
        check(editor.poll() is None, "the editor keeps running after a failed open")
        check("missing.glb" in open(os.path.join(out_dir, "editor.log")).read(),
              "the failed open is reported on stderr")
        xdo("mousemove", 300, 700)
        settle()
        check(saved()["light"]["ambientIntensity"] > 0.29, "the scene and setup survive the failed open")

        grab("8_final.png")
        # --- quit cleanly: the layout persists.
        xdo("key", "ctrl+q")
        try:
            code = editor.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            code = None
        check(code == 0, "Ctrl+Q quits with status 0 (got %s)" % code)
        ini = os.path.join(out_dir, "config", "lightlab", "imgui.ini")
        check(os.path.exists(ini), "the window layout was written to %s" % ini)
    except Exception as e:  # noqa: BLE001 - any failure of the harness is a test failure
        failures.append("harness: %r" % e)
        log("FAIL  harness: %r" % e)
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    p.kill()
        log("editor log:\n" + open(os.path.join(out_dir, "editor.log")).read()
            if os.path.exists(os.path.join(out_dir, "editor.log")) else "")
        log("screenshots in " + out_dir)
    if failures:
        log("%d check(s) failed:\n  " % len(failures) + "\n  ".join(failures))
        return 1
    log("all GUI checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
