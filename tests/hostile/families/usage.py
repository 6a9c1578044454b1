"""Usage is checked before any work (exit 2, nothing rendered, the previous output intact), and large
outputs render in tiles within a 1.2 GB address-space limit."""
import json
import os
from pathlib import Path

import png
from case import Case

AS_LIMIT_MB = 1200


def _big_png(path, width, height):
    """Whole and of the right size, checked by streaming (a 16384^2 PNG is too big to unfilter here)."""
    def check(rc, err, work):
        data = Path(path).read_bytes() if Path(path).exists() else None
        why = png.structure_problem(data)
        if why:
            return "output: " + why
        w, h = png.size(data)
        if (w, h) != (width, height):
            return "output is %dx%d, expected %dx%d" % (w, h, width, height)
        total = lit = 0
        for raw in png.inflated(data):
            total += len(raw)
            lit += len(raw) - raw.count(0)
        if total != height * (width * 4 + 1):
            return "pixel data of %d bytes, expected %d" % (total, height * (width * 4 + 1))
        if lit < 1000:  # filtered (UP) rows are zeros where nothing changes: a blank picture is all zeros
            return "nothing drawn"
        os.remove(path)  # gigabytes of PNG: not kept
        return None
    return check


def _nothing_written(*names):
    def check(rc, err, work):
        made = [n for n in names if (Path(work) / n).exists()]
        return "wrote %s" % made if made else None
    return check


def cases(work):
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
        Case("settings_size_renders", ["--settings", str(work / "ok.json"), "-o", out], 0, output=out),
    ]
    # Large outputs in tiles, under the address-space limit.
    for name, args, w, h in (
            ("size_16384_square", ["builtin:sphere", "--size", "16384x16384"], 16384, 16384),
            ("size_16384_msaa16", ["builtin:torus", "--size", "16384x16384", "--msaa", "16"], 16384, 16384),
            ("size_8192_arrows_msaa4", ["builtin:sphere:50000", "--size", "8192x8192", "--msaa", "4",
                                        "--show-normals", "0.1"], 8192, 8192),
            ("size_16384_wide", ["builtin:cube", "--size", "16384x3", "--background", "0.1,0.2,0.3,0.5"], 16384, 3),
            ("size_16384_tall", ["builtin:cube", "--size", "1x16384"], 1, 16384),
            ("size_4096_transparent", ["builtin:torus", "--size", "4096x4096", "--background", "0,0,0,0"],
             4096, 4096)):
        path = str(work / (name + ".png"))
        result.append(Case(name, args + ["-o", path], 0, check=_big_png(path, w, h), **limit))
    # The same picture through small tiles is still a valid picture (the C++ tests compare the pixels).
    tiled = str(work / "tiled.png")
    result.append(Case("forced_small_tiles", ["builtin:torus", "--size", "640x480", "--tile-pixels", "20000",
                                              "-o", tiled], 0, output=tiled,
                       lit=((0, 0, 0), 0.05, 20), **limit))
    return result
