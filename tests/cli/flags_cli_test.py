#!/usr/bin/env python3
"""Every lightlab-render option at the command line, each checked by its effect on the pixels (or on the
file it writes) against what expected_picture.py works out from the definitions: the light, the normals
and their weighting, weld and crease, the shading, the normal matrix, the view modes, sRGB, the camera,
the background, MSAA, the wireframe, the normal arrows, the PNG level, external URIs and the load
budget. Where a flag changes the picture, the expectation with and without it must differ too, so a
flag the program ignores fails.
usage: flags_cli_test.py LIGHTLAB_RENDER WORK_DIR"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "pylib")]
import png  # noqa: E402
import expected_picture as ep  # noqa: E402
import overlay_checks  # noqa: E402

render, work = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)
failures, checks = 0, 0


def check(what, ok, detail=""):
    global failures, checks
    checks += 1
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else ": " + detail), flush=True)
    failures += 0 if ok else 1
    return ok


def run(*args):
    return subprocess.run([render, *args], capture_output=True, text=True)


shots = 0


def shot(model, *args):
    """The picture of `model` with `args`, or None (the failure reported) when it did not render."""
    global shots
    shots += 1
    out = "shot%03d.png" % shots
    r = run(model, "-o", out, *args)
    if r.returncode != 0:
        check("lightlab-render %s %s" % (model, " ".join(args)), False, r.stderr.strip())
        return None
    return png.read(out)


def light_args(lt):
    """The command line that sets the light `lt` (all four values, so no default light is chosen)."""
    text = lambda v: ",".join(repr(float(c)) for c in v)
    return ["--light-dir", text(lt["dir"]), "--ambient", repr(lt["ambient"]), "--diffuse", repr(lt["diffuse"]),
            "--light-color", text(lt["color"])]


LIGHT = light_args(ep.DEFAULT_LIGHT)


def picture(what, model_file, model, camera, flags, want, without=None, least=40):
    """Renders with `flags` and compares every decided pixel with the expectation `want` (kwargs of
    expected_image; "corners" the corner normals). With `without` (the expectation when the flag is not
    given) that expectation must differ from `want` in at least `least` pixels."""
    corners = want.pop("corners")
    expected = ep.expected_image(model, camera, corners, **want)
    if without is not None:
        other = ep.expected_image(model, camera, without.pop("corners"), **without)
        n = ep.differing(expected, other)
        check("%s: the expectation changes in %d pixels" % (what, n), n >= least, "too few to tell")
    image = shot(model_file, *camera.args(), *light_args(want["light"]), *flags)
    if image is None:
        return
    compared, bad = ep.mismatches(image, expected)
    check("%s: %d pixels as worked out" % (what, compared), compared > 0.5 * camera.w * camera.h and not bad,
          "%d of %d differ, e.g. %s" % (len(bad), compared, bad[:4]))


def light(**kw):
    d = dict(ep.DEFAULT_LIGHT)
    d.update(kw)
    return d


cam = ep.Camera((0.0, 0.0, 4.0))
flat = ep.quad()
flat_file = flat.write(os.path.join(work, "quad.gltf"))
tilted = ep.quad(z_normal=(0.0, 0.8660254, 0.5))
tilted_file = tilted.write(os.path.join(work, "tilted.gltf"))
tent = ep.tent()
tent_file = tent.write(os.path.join(work, "tent.gltf"))
split = ep.tent(split=True)
split_file = split.write(os.path.join(work, "split.gltf"))
oblique = ep.Camera((0.4, -0.9, 3.2), target=(0.1, 0.05, 0.2))

# ---- the light: each value against the default ------------------------------------------------------
L0 = ep.DEFAULT_LIGHT
tent_smooth = ep.corner_normals(tent, "vertex", "angle")
base = dict(corners=tent_smooth, light=L0)
for flag, changed in (("--light-color", light(color=(1, 0.5, 0.25))), ("--ambient", light(ambient=0.35)),
                      ("--diffuse", light(diffuse=0.45)), ("--light-dir", light(dir=(0.6, -0.3, -0.74)))):
    picture("%s (the light's flags set together)" % flag, tent_file, tent, cam, ["--weighting", "angle"],
            dict(corners=tent_smooth, light=changed), dict(base))

# ---- normals: where they come from, how they are weighted, welded and creased -----------------------
for mode, other in (("file", "face"), ("face", "file"), ("vertex", "file")):
    picture("--normals %s on a quad whose file normals lean 60 degrees" % mode, tilted_file, tilted, cam,
            ["--normals", mode], dict(corners=ep.corner_normals(tilted, mode), light=L0),
            dict(corners=ep.corner_normals(tilted, other), light=L0))
picture("--normals face on the shared-ridge tent", tent_file, tent, oblique, ["--normals", "face"],
        dict(corners=ep.corner_normals(tent, "face"), light=L0),
        dict(corners=ep.corner_normals(tent, "vertex"), light=L0))
side = light(dir=(-0.6, 0.0, -0.8))  # the normals' X shows
for weighting, other in (("uniform", "angle"), ("angle", "uniform"), ("area", "angle")):
    picture("--weighting %s on the tent" % weighting, tent_file, tent, oblique,
            ["--normals", "vertex", "--weighting", weighting],
            dict(corners=ep.corner_normals(tent, "vertex", weighting), light=side),
            dict(corners=ep.corner_normals(tent, "vertex", other), light=side))
picture("--weld smooths across the split tent's ridge", split_file, split, cam,
        ["--normals", "vertex", "--weighting", "angle", "--weld"],
        dict(corners=ep.corner_normals(split, "vertex", "angle", weld=True), light=L0),
        dict(corners=ep.corner_normals(split, "vertex", "angle"), light=L0))
picture("--crease 60 keeps the welded ridge (90 degrees) sharp", split_file, split, cam,
        ["--normals", "vertex", "--weighting", "angle", "--weld", "--crease", "60"],
        dict(corners=ep.corner_normals(split, "vertex", "angle", weld=True, crease=60), light=L0),
        dict(corners=ep.corner_normals(split, "vertex", "angle", weld=True), light=L0))
picture("--crease 120 leaves it smooth", split_file, split, cam,
        ["--normals", "vertex", "--weighting", "angle", "--weld", "--crease", "120"],
        dict(corners=ep.corner_normals(split, "vertex", "angle", weld=True, crease=120), light=L0))

# ---- shading, the normal matrix, the views ----------------------------------------------------------
picture("--shading vertex (Gouraud) on the smooth tent", tent_file, tent, cam,
        ["--weighting", "angle", "--shading", "vertex"],
        dict(corners=tent_smooth, light=L0, shading="vertex"), dict(base), least=20)
slope = ep.Model([(-1, -1, 1), (1, -1, -1), (1, 1, -1), (-1, 1, 1)], [(0, 1, 2), (0, 2, 3)],
                 [ep.unit((1, 0, 1))] * 4, node_scale=(0.4, 1, 1))
slope_file = slope.write(os.path.join(work, "slope.gltf"))
slope_cam = ep.Camera((0.0, 0.0, 5.0))
for matrix, other in (("inverse-transpose", "world"), ("world", "inverse-transpose")):
    picture("--normal-matrix %s under a node scale of (0.4, 1, 1)" % matrix, slope_file, slope, slope_cam,
            ["--normal-matrix", matrix], dict(corners=ep.corner_normals(slope, "file"), light=L0, matrix=matrix),
            dict(corners=ep.corner_normals(slope, "file"), light=L0, matrix=other))
for view in ("ambient", "diffuse", "cosine", "normals", "bands"):
    picture("--view %s" % view, tent_file, tent, cam, ["--weighting", "angle", "--view", view],
            dict(corners=tent_smooth, light=L0, view=view), dict(base))
picture("--srgb encodes the output (and the background stays black)", tent_file, tent, cam,
        ["--weighting", "angle", "--srgb"], dict(corners=tent_smooth, light=L0, srgb=True), dict(base))
textured = ep.quad(texel=(100, 100, 100))
textured_file = textured.write(os.path.join(work, "textured.gltf"))
picture("--srgb decodes an sRGB texture, then encodes", textured_file, textured, cam, ["--srgb"],
        dict(corners=ep.corner_normals(textured, "file"), light=light(ambient=0.5, diffuse=0.0), srgb=True),
        dict(corners=ep.corner_normals(textured, "file"), light=light(ambient=0.5, diffuse=0.0)))
picture("--background 0.2,0.4,0.6", flat_file, flat, cam, ["--background", "0.2,0.4,0.6"],
        dict(corners=ep.corner_normals(flat, "file"), light=L0, background=(0.2, 0.4, 0.6, 1.0)),
        dict(corners=ep.corner_normals(flat, "file"), light=L0))
# Straight alpha: where nothing covers a pixel there is no colour to keep.
picture("--background 0.2,0.4,0.6,0 is transparent", flat_file, flat, cam, ["--background", "0.2,0.4,0.6,0"],
        dict(corners=ep.corner_normals(flat, "file"), light=L0, background=(0.0, 0.0, 0.0, 0.0)),
        dict(corners=ep.corner_normals(flat, "file"), light=L0))

# ---- the camera: every part of it moves the picture as the pinhole model says -----------------------
rect = ep.quad(half=(1.0, 0.5))
rect_file = rect.write(os.path.join(work, "rect.gltf"))
rect_corners = ep.corner_normals(rect, "file")
square = (72, 72)
for what, camera, other in (
        ("--camera-up 1,0,0 turns the picture a quarter turn", ep.Camera((0, 0, 3.5), up=(1, 0, 0), size=square),
         ep.Camera((0, 0, 3.5), size=square)),
        ("--camera-up 1,1,0 an eighth", ep.Camera((0, 0, 3.5), up=(1, 1, 0), size=square),
         ep.Camera((0, 0, 3.5), size=square)),
        ("--camera-eye off axis", ep.Camera((1.5, 0.7, 3.0)), ep.Camera((0, 0, 4.0))),
        ("--camera-target off centre", ep.Camera((0, 0, 4.0), target=(0.4, -0.3, 0)), ep.Camera((0, 0, 4.0))),
        ("--fov 25", ep.Camera((0, 0, 4.0), fov=25.0), ep.Camera((0, 0, 4.0)))):
    want = ep.expected_image(rect, camera, rect_corners, light=L0)
    n = ep.differing(want, ep.expected_image(rect, other, rect_corners, light=L0))
    check("%s: the expectation changes in %d pixels" % (what, n), n >= 100)
    image = shot(rect_file, *camera.args(), *LIGHT)
    if image:
        compared, bad = ep.mismatches(image, want)
        check("%s: %d pixels as worked out" % (what, compared), not bad and compared > 1000,
              "%d differ, e.g. %s" % (len(bad), bad[:4]))
check("--size 50x30 sets the picture's size", (lambda i: i and (i.width, i.height) == (50, 30))(
    shot("builtin:cube", "--size", "50x30")))

# ---- overlays, MSAA, the PNG level, external URIs, the load budget: overlay_checks.py ---------------
overlay_checks.run_all(check, shot, run, LIGHT, work)

print("%d of %d checks failed" % (failures, checks))
sys.exit(1 if failures or not checks else 0)
