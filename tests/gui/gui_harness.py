"""Shared harness of the GUI tests: an Xvfb display of its own, the real editor on it with its test-only UI
map (LIGHTLAB_UI_MAP, ui/ui_map.hpp), xdotool to drive it, and screenshots read back as pixels (with
tests/pylib/png.py, the Python tests' one PNG reader). The hostile tests open their editor cases on its
Display too."""
import json
import os
import select
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import png  # noqa: E402

TIMEOUT = 20.0  # seconds for any single wait
SUN_RGB = (255, 200, 40)  # the gizmo's sun handle (ui/gizmo.hpp kSunHandleColor)
VIEW_BOX = (10, 30, 1280 - 380, 790)  # a 1280x800 editor's viewport, left of the sidebar, under the menu bar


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


def read_png(path):
    """Image(width, height, channels, rows, text) of the PNG at `path`."""
    return png.read(path)


class Screen:
    """A screenshot's pixels."""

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

    def bbox(self, rgb, box, tol=10):
        """(x0, y0, x1, y1) around the pixels in `box` within `tol` of `rgb`, or None where fewer than 10 are."""
        xs, ys = self._matching(rgb, box, tol)
        if len(xs) < 10:
            return None
        return min(xs), min(ys), max(xs) + 1, max(ys) + 1

    def _matching(self, rgb, box, tol):
        xs, ys = [], []
        x0, y0, x1, y1 = box
        for y in range(y0, y1):
            for x in range(x0, x1):
                p = self.px(x, y)
                if all(abs(p[i] - rgb[i]) <= tol for i in range(3)):
                    xs.append(x)
                    ys.append(y)
        return xs, ys

    def find(self, rgb, box, tol=10):
        """The centre of the pixels in `box` within `tol` of `rgb`, or None where fewer than 10 are."""
        xs, ys = self._matching(rgb, box, tol)
        if len(xs) < 10:
            return None
        return sum(xs) // len(xs), sum(ys) // len(ys)


def differing(a, b, box, tol=8):
    """How many pixels in `box` differ between the screens by more than `tol` in some channel."""
    x0, y0, x1, y1 = box
    n = 0
    for y in range(y0, y1):
        if a.ch == b.ch and a.rows[y][x0 * a.ch:x1 * a.ch] == b.rows[y][x0 * b.ch:x1 * b.ch]:
            continue  # the row's bytes are equal: nothing in it differs
        for x in range(x0, x1):
            if max(abs(p - q) for p, q in zip(a.px(x, y), b.px(x, y))) > tol:
                n += 1
    return n


def cpu_ticks(pid):
    """The CPU time process `pid` has used, in clock ticks."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])  # utime + stime (fields 14 and 15)


class Display:
    """An Xvfb server of its own, so tests can run side by side. Xvfb picks the display number itself
    (-displayfd) and writes it to a pipe once it accepts connections: no other X server on the machine,
    a test's or anyone's, can take the number between its choice and the start. Its stderr goes to
    out_dir/xvfb.log (nowhere without out_dir)."""

    def __init__(self, out_dir=None, size="1400x900"):
        self.proc = None
        log = open(os.path.join(out_dir, "xvfb.log"), "w") if out_dir else subprocess.DEVNULL
        read_end, write_end = os.pipe()
        try:
            self.proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", size + "x24",
                                          "-nolisten", "tcp"], stdout=subprocess.DEVNULL, stderr=log,
                                         pass_fds=(write_end,))
            os.close(write_end)
            write_end = None
            self.number = self._number_from(read_end)
        except BaseException:
            self.close()
            raise
        finally:
            if write_end is not None:
                os.close(write_end)
            os.close(read_end)
            if out_dir:
                log.close()  # Xvfb has its own copy
        self.name = ":%d" % self.number

    def _number_from(self, fd):
        """The display number Xvfb writes to `fd` ("N\\n"), read within TIMEOUT."""
        deadline, text = time.time() + TIMEOUT, b""
        while not text.endswith(b"\n"):
            left = deadline - time.time()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                raise RuntimeError("Xvfb did not start within %.0f s" % TIMEOUT)
            part = os.read(fd, 64)
            if not part:  # every writer gone: Xvfb exited without a display
                raise RuntimeError("Xvfb did not start (exit status %s)" % self.proc.wait())
            text += part
        return int(text)

    def close(self):
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()


def editor_env(display, config_home, **extra):
    """The environment of an editor on `display` keeping its configuration in `config_home`."""
    env = dict(os.environ, DISPLAY=display.name, XDG_CONFIG_HOME=config_home, **extra)
    # Under AddressSanitizer the editor runs without LeakSanitizer: Mesa's GLX driver (dlopen'ed, no
    # frame pointers) leaks a few bytes that LSan can only attribute to the executable itself, so no
    # suppression could name them without hiding LightLab's own. ASan and UBSan stay on; the unit
    # tests cover the editor's logic with LSan. LIGHTLAB_GUI_LSAN=1 turns it back on.
    if os.environ.get("LIGHTLAB_GUI_LSAN") != "1":
        env["ASAN_OPTIONS"] = (os.environ.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    return env


class Editor:
    """One lightlab process on `display` at `size`, its config in out_dir/config, its UI map in out_dir and
    its output in out_dir/NAME.log. Without `ui_map` the editor runs as a user starts it, no test-only map
    written: the harness then waits for its window instead, and item(), value() and click() have nothing
    to read."""

    def __init__(self, lightlab, display, out_dir, args=(), name="editor", wait_loaded=True, size="1280x800",
                 ui_map=True):
        self.out_dir = out_dir
        self.map_path = os.path.join(out_dir, name + "_ui.json")
        if os.path.exists(self.map_path):
            os.remove(self.map_path)
        extra = {"LIGHTLAB_UI_MAP": self.map_path} if ui_map else {}
        self.env = editor_env(display, os.path.join(out_dir, "config"), **extra)
        self.log_path = os.path.join(out_dir, name + ".log")
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen([lightlab] + list(args) + ["--size", size], env=self.env, cwd=out_dir,
                                     stdout=self.log, stderr=subprocess.STDOUT)
        start_timeout = float(os.environ.get("LIGHTLAB_GUI_START_TIMEOUT", "60"))
        if not ui_map:
            self.window = self.xdo("search", "--sync", "--name", "LightLab", timeout=start_timeout).split()[0]
            return
        self.wait_for(lambda: self.map() is not None, "the editor's first frame", timeout=start_timeout)
        if wait_loaded:  # the model loads on a worker thread; the map says "loading" meanwhile
            self.wait_for(lambda: "loading" not in self.map()["values"], "the model to load", timeout=start_timeout)
        self.xdo("mousemove", 300, 700)  # onto the window, so keys go to it (there is no window manager)
        time.sleep(0.3)

    def alive(self):
        return self.proc.poll() is None

    def xdo(self, *args, timeout=TIMEOUT):
        """Runs xdotool on the editor's display; returns what it printed."""
        return subprocess.run(["xdotool"] + [str(a) for a in args], env=self.env, timeout=timeout, check=True,
                              capture_output=True, text=True).stdout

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

    def save(self, path, at=(300, 700), timeout=TIMEOUT):
        """Ctrl+S, the pointer first moved to `at` (over the viewport, so the key goes to the window; None
        leaves it where it is); returns the text of the settings file `path` this Ctrl+S wrote. The old file
        is moved aside first (to PATH.before-save), so what is read can only be this save's: a Ctrl+S that
        writes nothing times out instead of handing back the last save's file."""
        aside = path + ".before-save"
        if os.path.exists(path):
            os.replace(path, aside)
        if at is not None:
            self.xdo("mousemove", *at)
        self.xdo("key", "ctrl+s")
        self.wait_for(lambda: os.path.exists(path), "Ctrl+S to write " + path, timeout=timeout)
        with open(path) as f:  # written beside and renamed by the editor: whole once it is there
            return f.read()

    def grab(self, name):
        """A screenshot of the whole display through the X server, kept as out_dir/NAME."""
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
