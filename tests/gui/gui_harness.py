"""Shared harness of the GUI tests: an Xvfb display, the real editor on it with its test-only UI map
(LIGHTLAB_UI_MAP, ui/ui_map.hpp) and xdotool to drive it. The PNG reader is editor_gui_test.py's."""
import json
import os
import shutil
import subprocess
import time

from editor_gui_test import Screen, differing, free_display, read_png  # noqa: F401 (re-exported)

TIMEOUT = 20.0


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, cond, what):
        print(("ok    " if cond else "FAIL  ") + what, flush=True)
        if not cond:
            self.failures.append(what)
        return cond

    def result(self):
        if self.failures:
            print("%d check(s) failed:\n  " % len(self.failures) + "\n  ".join(self.failures), flush=True)
            return 1
        print("all checks passed", flush=True)
        return 0


class Display:
    """An Xvfb server of its own, so tests can run side by side."""

    def __init__(self, out_dir):
        self.number = free_display()
        self.proc = subprocess.Popen(["Xvfb", ":%d" % self.number, "-screen", "0", "1400x900x24", "-nolisten", "tcp"],
                                     stdout=subprocess.DEVNULL, stderr=open(os.path.join(out_dir, "xvfb.log"), "w"))
        deadline = time.time() + TIMEOUT
        while not os.path.exists("/tmp/.X11-unix/X%d" % self.number):
            if time.time() > deadline or self.proc.poll() is not None:
                raise RuntimeError("Xvfb did not start")
            time.sleep(0.1)

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()


class Editor:
    """One lightlab process on `display`, its config in out_dir/config, its UI map in out_dir."""

    def __init__(self, lightlab, display, out_dir, args=(), name="editor", wait_loaded=True):
        self.out_dir = out_dir
        self.map_path = os.path.join(out_dir, name + "_ui.json")
        if os.path.exists(self.map_path):
            os.remove(self.map_path)
        self.env = dict(os.environ, DISPLAY=":%d" % display.number, XDG_CONFIG_HOME=os.path.join(out_dir, "config"),
                        LIGHTLAB_UI_MAP=self.map_path)
        # Under AddressSanitizer the editor runs without LeakSanitizer: Mesa's GLX driver (dlopen'ed, no
        # frame pointers) leaks a few bytes that LSan can only attribute to the executable itself, so no
        # suppression could name them without hiding LightLab's own. ASan and UBSan stay on; the unit
        # tests cover the editor's logic with LSan. LIGHTLAB_GUI_LSAN=1 turns it back on.
        if os.environ.get("LIGHTLAB_GUI_LSAN") != "1":
            self.env["ASAN_OPTIONS"] = (os.environ.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
        self.log_path = os.path.join(out_dir, name + ".log")
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen([lightlab] + list(args) + ["--size", "1280x800"], env=self.env, cwd=out_dir,
                                     stdout=self.log, stderr=subprocess.STDOUT)
        self.wait_for(lambda: self.map() is not None, "the editor's first frame",
                      timeout=float(os.environ.get("LIGHTLAB_GUI_START_TIMEOUT", "60")))
        if wait_loaded:  # the model loads on a worker thread; the map says "loading" meanwhile
            self.wait_for(lambda: "loading" not in self.map()["values"], "the model to load",
                          timeout=float(os.environ.get("LIGHTLAB_GUI_START_TIMEOUT", "60")))
        self.xdo("mousemove", 300, 700)  # onto the window, so keys go to it (there is no window manager)
        time.sleep(0.3)

    def alive(self):
        return self.proc.poll() is None

    def xdo(self, *args, timeout=TIMEOUT):
        subprocess.run(["xdotool"] + [str(a) for a in args], env=self.env, timeout=timeout, check=True,
                       capture_output=True)

    def map(self):
        try:
            with open(self.map_path) as f:
                return json.load(f)
        except (OSError, ValueError):
            return None

    def item(self, name):
        m = self.map()
        return m["items"].get(name) if m else None

    def value(self, name):
        m = self.map()
        return m["values"].get(name) if m else None

    def wait_for(self, predicate, what, timeout=TIMEOUT):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if not self.alive():
                raise RuntimeError("the editor died waiting for " + what + ":\n" + self.output())
            try:
                result = predicate()
            except (KeyError, TypeError, IndexError):
                result = None
            if result:
                return result
            time.sleep(0.05)
        raise RuntimeError("timed out waiting for " + what)

    def click(self, name, button=1):
        rect = self.wait_for(lambda: self.item(name)["rect"], name + " in the UI map")
        x, y = int((rect[0] + rect[2]) / 2), int((rect[1] + rect[3]) / 2)
        self.xdo("mousemove", x, y)
        time.sleep(0.1)
        self.xdo("click", button)
        return x, y

    def grab(self, name):
        path = os.path.join(self.out_dir, name)
        subprocess.run(["import", "-window", "root", path], env=self.env, timeout=TIMEOUT, check=True,
                       capture_output=True)
        return Screen(path)

    def output(self):
        self.log.flush()
        return open(self.log_path).read()

    def stop(self, kill=False):
        if self.alive():
            if kill:
                self.proc.kill()
            else:
                self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return self.proc.returncode


def fresh_dir(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path
