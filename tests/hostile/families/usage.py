"""Usage is checked before any work (exit 2, nothing rendered, the previous output intact), and large
outputs render in tiles within a 1.2 GB address-space limit."""
import json
import os
import subprocess
from pathlib import Path

import png_check
from case import Case

AS_LIMIT_MB = 1200
BACKGROUND, BACKGROUND_RGB = "0.2,0.4,0.6", (51, 102, 153)  # not black: a black speckle shows


def tile_rows(width, height, samples):
    """The tile height the tiled output cuts a picture into (render/image/tiled_output.cpp tileGrid): tiles
    as wide as the picture (every side here fits one GL renderbuffer), as tall as the per-tile pixel
    budget kDefaultTilePixels (tiled_output.hpp) shared among the MSAA samples allows."""
    budget = max((8 << 20) // max(samples, 1), 1)
    return max(1, min(budget // width, height))


def _rgba(background):
    """The 8-bit straight-alpha RGBA of a --background value (opaque black by default)."""
    return tuple(round(float(v) * 255) for v in background.split(",")) if background else (0, 0, 0, 255)


def _big_png(render, work, name, args, width, height, samples=1, background=None, reference_scale=16,
             arrows=False):
    """A check of a picture too big to hold, streamed row by row: tile by tile, the fraction of pixels the
    model covers (not the background) matches the same model drawn at 1/reference_scale the size in one
    tile, over the same band of the picture, within 0.04; and the rows it covers are one unbroken run (a
    tile left blank inside it breaks that). A blank picture covers nothing. With normal `arrows` (2 pixels
    wide at any size, so thicker in a small picture) the reference is the model without them, which the
    arrows can only add to, and the arrows stand off the model: rows between them may be empty."""
    bg = _rgba(background)
    extra = ["--background", background] if background else []

    def reference():
        path = work / (name + "_reference.png")
        w, h = width // reference_scale, height // reference_scale
        shown = args[:args.index("--show-normals")] + args[args.index("--show-normals") + 2:] if arrows else args
        run = subprocess.run([render] + shown + extra + ["--size", "%dx%d" % (w, h), "-o", str(path)],
                             capture_output=True, timeout=120)
        if run.returncode or not path.exists():
            return None
        _, _, covered = png_check.coverage_by_row(path.read_bytes(), bg)
        return covered

    def check(data):
        w, h, covered = png_check.coverage_by_row(data, bg)
        os.remove(work / (name + ".png"))  # gigabytes of pixels: not kept
        rows = [y for y in range(h) if covered[y]]
        if not rows:
            return "nothing drawn"
        gaps = [y for y in range(rows[0], rows[-1]) if not covered[y]] if not arrows else []
        if gaps:
            return "%d rows inside the model (%d..%d) are blank, the first %d" % (len(gaps), rows[0], rows[-1],
                                                                                  gaps[0])
        if reference_scale is None:
            return None
        ref = reference()
        if ref is None:
            return "the %dx%d reference picture was not written" % (w // reference_scale, h // reference_scale)
        step = tile_rows(w, h, samples)
        for y0 in range(0, h, step):
            y1 = min(y0 + step, h)
            got = sum(covered[y0:y1]) / float(w * (y1 - y0))
            r0, r1 = y0 // reference_scale, max(y1 // reference_scale, y0 // reference_scale + 1)
            want = sum(ref[r0:r1]) / float((w // reference_scale) * (r1 - r0))
            if got < want - 0.04 or (got > want + 0.04 and not arrows):
                return "the tile of rows %d..%d covers %.3f of its pixels, the reference %.3f" % (
                    y0, y1 - 1, got, want)
        return None
    return check


def _nothing_written(*names):
    def check(rc, err, work):
        made = [n for n in names if (Path(work) / n).exists()]
        return "wrote %s" % made if made else None
    return check


def cases(work, render):
    out = str(work / "shot.png")
    (work / "cube.png").mkdir()  # the default output of builtin:cube is a folder here
    os.mkfifo(work / "export_pipe.gltf")
    (work / "size.json").write_text(json.dumps({"output": {"width": 20000, "height": 100}}))
    (work / "height.json").write_text(json.dumps({"output": {"width": 64, "height": 16385}}))
    (work / "ok.json").write_text(json.dumps({"output": {"width": 64, "height": 48}}))
    limit = dict(max_mb=AS_LIMIT_MB)
    result = [
        # Usage errors: exit 2 before rendering, the previous output kept byte for byte.
        Case("export_obj", ["--export-gltf", "x.obj", "-o", out], 2, names="x.obj", reason=".gltf or .glb",
             output=out),
        Case("export_no_extension", ["--export-gltf", str(work / "model"), "-o", out], 2, names="model",
             output=out),
        Case("export_empty", ["--export-gltf", "", "-o", out], 2, names="--export-gltf", output=out),
        Case("output_empty", ["builtin:cube", "-o", ""], 2, names="-o", check=_nothing_written("cube.png/x")),
        Case("output_empty_default_model", ["-o", ""], 2, names="-o", check=_nothing_written("pyramid.png")),
        Case("model_empty", ["", "-o", out], 2, names="model", reason="empty", output=out),
        Case("settings_empty", ["--settings", "", "-o", out], 2, names="--settings", output=out),
        Case("default_output_is_a_folder", ["builtin:cube"], 2, names="cube.png",
             check=lambda rc, err, w: None if (w / "cube.png").is_dir() else "the folder was replaced"),
        Case("export_to_device", ["--export-gltf", "/dev/null", "-o", out], 2, names="/dev/null", output=out),
        Case("export_to_fifo", ["--export-gltf", str(work / "export_pipe.gltf"), "-o", out], 2,
             names="export_pipe.gltf", output=out, max_seconds=20),
        Case("export_missing_folder", ["--export-gltf", str(work / "no" / "x.glb"), "-o", out], 2,
             names="x.glb", reason="does not exist", output=out),
        Case("output_missing_folder_and_bad_model", [str(work / "absent.gltf"), "-o", str(work / "no" / "y.png")],
             2, names="y.png"),
        Case("size_too_large", ["--size", "16385x16", "-o", out], 2, names="--size", output=out),
        Case("size_zero", ["--size", "0x16", "-o", out], 2, names="--size", output=out),
        Case("size_garbage", ["--size", "12x", "-o", out], 2, names="--size", output=out),
        # A size from a settings file is that file's error.
        Case("settings_width_20000", ["--settings", str(work / "size.json"), "-o", out], 1, names="size.json",
             reason="1..16384", output=out),
        Case("settings_height_16385", ["--settings", str(work / "height.json"), "-o", out], 1,
             names="height.json", reason="1..16384", output=out),
        Case("settings_size_renders", ["--settings", str(work / "ok.json"), "-o", out], 0, output=out,
             size=(64, 48)),
    ]
    # Large outputs in tiles, under the address-space limit, each tile checked against a small reference.
    for name, args, w, h, samples, background, scale in (
            ("size_16384_square", ["builtin:sphere"], 16384, 16384, 1, None, 16),
            ("size_16384_msaa16", ["builtin:torus", "--msaa", "16"], 16384, 16384, 16, None, 16),
            ("size_8192_arrows_msaa4", ["builtin:sphere:50000", "--msaa", "4", "--show-normals", "0.1"],
             8192, 8192, 4, None, 8),
            ("size_16384_wide", ["builtin:cube"], 16384, 3, 1, "0.1,0.2,0.3,0.5", None),
            ("size_16384_tall", ["builtin:cube"], 1, 16384, 1, None, None),
            ("size_4096_transparent", ["builtin:torus"], 4096, 4096, 1, "0,0,0,0", 4)):
        path = str(work / (name + ".png"))
        shown = args + (["--background", background] if background else [])
        result.append(Case(name, shown + ["--size", "%dx%d" % (w, h), "-o", path], 0, output=path,
                           big=_big_png(render, work, name, args, w, h, samples, background, scale,
                                        arrows="--show-normals" in args), **limit))
    # The same picture through small tiles is still a valid picture (the C++ tests compare the pixels).
    tiled = str(work / "tiled.png")
    result.append(Case("forced_small_tiles", ["builtin:torus", "--size", "640x480", "--tile-pixels", "20000",
                                              "--background", BACKGROUND, "-o", tiled], 0, output=tiled,
                       lit=(BACKGROUND_RGB, 0.05, 20), **limit))
    return result
