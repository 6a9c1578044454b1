"""Any finite scale: a sphere 1e-30 to 1e30 across (in its positions or by its node's scale), far from
the origin, seen from 1e20 away, lit from tiny and huge light directions: each renders, lit."""

import gltf_fixtures as g
from case import Case

BACKGROUND = "0.2,0.4,0.6"
BACKGROUND_RGB = (51, 102, 153)
# Ambient 0.1 on a white surface is 25.5; a NaN normal or a flat +Z fallback facing away shows darker.
LIT = (BACKGROUND_RGB, 0.15, 24)
SIZE = ["--size", "160x120"]


# The UV sphere's pole vertices lie only in its zero-area pole triangles: the editor says so (the
# renderer gives them the +Z fallback normal without a word).
POLES = ("vertices have only degenerate triangles around them: drawn with the +Z fallback normal",)


def render_case(name, model, work, extra=(), editor=False, warnings=()):
    out = str(work / (name + ".png"))
    return Case(name, [model, "-o", out, "--background", BACKGROUND] + SIZE + list(extra), 0, output=out,
                lit=LIT, editor_args=[model] if editor else None, warnings=warnings,
                editor_warnings=POLES + tuple(warnings))


def cases(work):
    result = []
    for k in range(-30, 31, 3):
        model = g.write_sphere_gltf(work / ("positions_1e%d.gltf" % k), radius=10.0 ** k)
        result.append(render_case("positions_1e%d" % k, model, work, editor=k in (-30, 30)))
        model = g.write_sphere_gltf(work / ("node_1e%d.gltf" % k), node_scale=10.0 ** k)
        result.append(render_case("node_scale_1e%d" % k, model, work, editor=k in (-27, 27)))
    for k in (-30, 30):
        model = str(work / ("positions_1e%d.gltf" % k))
        result.append(render_case("face_normals_1e%d" % k, model, work, ["--normals", "face"]))
        for w in ("area", "max"):
            result.append(render_case("%s_weighting_1e%d" % (w, k), model, work, ["--weighting", w]))
    for e in range(3, 8):
        model = g.write_sphere_gltf(work / ("offset_1e%d.gltf" % e), offset=(10.0 ** e, 0.5 * 10.0 ** e, 0.0))
        result.append(render_case("offset_1e%d" % e, model, work, editor=e == 5))
    # File normals 1e-22 long: renormalised, not repaired, and lit like analytic ones.
    tiny = g.write_sphere_gltf(work / "tiny_normals.gltf", normals=lambda p: tuple(1e-22 * c for c in p))
    result.append(render_case("tiny_file_normals", tiny, work, warnings=("NORMALs are not unit length",)))
    # A camera 1e20 from the target (the sphere 1e19 across): not "equal to the target".
    big = g.write_sphere_gltf(work / "radius_1e19.gltf", radius=1e19)
    result.append(render_case("camera_eye_1e20", big, work,
                              ["--camera-eye", "0,0,1e20", "--camera-target", "0,0,0", "--fov", "15"],
                              editor=False))
    # Eye and target 6e38 apart: more than a float holds, not equal.
    huge = g.write_sphere_gltf(work / "radius_1e38.gltf", radius=1e38)
    result.append(render_case("camera_eye_3e38", huge, work,
                              ["--camera-eye", "0,0,3e38", "--camera-target", "0,0,-3e38"]))
    unit = str(work / "positions_1e0.gltf")
    for i, d in enumerate(("0,0,-1e-30", "3e38,3e38,3e38", "-1e-45,0,0")):
        result.append(render_case("light_dir_cli_%d" % i, unit, work, ["--light-dir", d]))
        settings = work / ("light_%d.json" % i)
        settings.write_text('{"light": {"direction": [%s]}}' % d)
        result.append(render_case("light_dir_settings_%d" % i, unit, work, ["--settings", str(settings)],
                                  editor=i == 1))
        result[-1].editor_args = [unit, "--settings", str(settings)] if i == 1 else None
    # Still refused: zero and non-finite directions (usage on the command line, the file in a settings file).
    for i, d in enumerate(("0,0,0", "0,nan,1", "inf,0,0", "0,0,-0")):
        result.append(Case("light_dir_refused_%d" % i, [unit, "-o", str(work / "refused.png"), "--light-dir", d],
                           2, names="light" if i in (0, 3) else "--light-dir", output=str(work / "refused.png")))
    zero = work / "zero_light.json"
    zero.write_text('{"light": {"direction": [0, 0, 0]}}')
    result.append(Case("light_dir_refused_in_file", [unit, "-o", str(work / "refused.png"), "--settings", str(zero)],
                       1, names="zero_light.json", output=str(work / "refused.png")))
    return result
