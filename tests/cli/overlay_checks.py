"""flags_cli_test.py's checks of the options that draw over the picture or change how it is made and
written: --wireframe, the normal arrows (--show-normals, --normals-max, --normals-width,
--normals-no-heads, --normals-color), --msaa, --png-level, --allow-external-uris and the load budget
(--max-texture-mb, --max-vertices, --max-triangles, --max-drawn-triangles)."""
import math
import os

import expected_picture as ep
import png

WIRE = (26, 204, 255)  # the wireframe's colour, (0.1, 0.8, 1.0)


def seg_distance(p, a, b):
    ab, ap = ep.sub(b, a), ep.sub(p, a)
    t = max(0.0, min(1.0, ep.dot(ap, ab) / ep.dot(ab, ab)))
    return math.dist(p, ep.add(a, ep.scale(ab, t)))


def pixel(image, x, y):
    c = image.channels
    return tuple(image.rows[y][x * c:(x + 1) * c])


def wireframe(check, shot, light, model, model_file, camera):
    """Every projected edge drawn in the wireframe's colour; 2 pixels away from every edge, the picture
    without it."""
    edges = set()
    for t in model.triangles:
        for k in range(3):
            edges.add(tuple(sorted((t[k], t[(k + 1) % 3]))))
    screen = [camera.project(p) for p in model.positions]
    segs = [(screen[i], screen[j]) for i, j in edges]
    image = shot(model_file, *camera.args(), *light, "--wireframe")
    if image is None:
        return
    on = total = 0
    for a, b in segs:
        for k in range(1, 20):
            x, y = ep.add(a, ep.scale(ep.sub(b, a), k / 20))
            total += 1
            # A one-pixel line of a diagonal edge may leave the very pixel of a point for its neighbour.
            near = [(int(x) + dx, int(y) + dy) for dx, dy in ((0, 0), (-1, 0), (1, 0), (0, -1), (0, 1))]
            on += any(max(abs(p - q) for p, q in zip(pixel(image, *n), WIRE)) <= 2 for n in near
                      if 0 <= n[0] < image.width and 0 <= n[1] < image.height)
    check("--wireframe: %d of %d points along the %d projected edges in its colour" % (on, total, len(segs)),
          on >= 0.95 * total, "edges not drawn")
    want = ep.expected_image(model, camera, ep.corner_normals(model, "file"), light=ep.DEFAULT_LIGHT)
    for y, row in enumerate(want):
        for x in range(len(row)):
            if min(seg_distance((x + 0.5, y + 0.5), a, b) for a, b in segs) < 2.0:
                row[x] = None
    compared, bad = ep.mismatches(image, want)
    check("--wireframe: %d pixels away from the edges as without it" % compared, compared > 2000 and not bad,
          "%d differ, e.g. %s" % (len(bad), bad[:4]))


def arrow_pixels(image, color):
    return {(x, y) for y in range(image.height) for x in range(image.width)
            if max(abs(p - q) for p, q in zip(pixel(image, x, y)[:3], color)) <= 2}


def components(points):
    """The 8-connected groups of a set of pixels."""
    left, groups = set(points), 0
    while left:
        groups += 1
        todo = [left.pop()]
        while todo:
            x, y = todo.pop()
            for n in ((x + dx, y + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)):
                if n in left:
                    left.remove(n)
                    todo.append(n)
    return groups


def arrows(check, shot, light, flat_file):
    """The quad seen edge on, its normals (+Z) pointing up the picture from its corners at x = +-1."""
    side = ep.Camera((0.0, -5.0, 0.0), up=(0.0, 0.0, 1.0))
    yellow = (255, 217, 26)  # the default arrow colour (1, 0.85, 0.1)
    args = [flat_file, *side.args(), *light]
    plain = shot(*args)
    check("no arrow without --show-normals", plain is not None and not arrow_pixels(plain, yellow))
    radius = math.sqrt(2.0)  # the quad's bounding sphere
    for length in (0.25, 0.6):
        image = shot(*args, "--show-normals", str(length))
        if image is None:
            continue
        px = arrow_pixels(image, yellow)
        top = min((y for x, y in px), default=None)
        _, tip = side.project((1.0, -1.0, length * radius))  # the nearer corners' arrows
        _, foot = side.project((1.0, -1.0, 0.0))
        check("--show-normals %s: the arrows rise from row %.1f to row %.1f (top drawn row %s)"
              % (length, foot, tip, top), top is not None and abs(top + 0.5 - tip) <= 1.5)
    image = shot(*args, "--show-normals", "0.6", "--normals-color", "0.2,1,0.4")
    check("--normals-color 0.2,1,0.4: arrows in (51, 255, 102), none in the default colour",
          image is not None and len(arrow_pixels(image, (51, 255, 102))) > 40 and not arrow_pixels(image, yellow))
    # One arrow (--normals-max 1: the first vertex's, at (-1, -1, 0)): its shaft's width across its middle,
    # and the widest row near its tip.
    x0, foot = side.project((-1.0, -1.0, 0.0))
    _, tip = side.project((-1.0, -1.0, 0.6 * radius))
    for width, heads in ((1, False), (6, False), (6, True), (2, True)):
        flags = ["--show-normals", "0.6", "--normals-max", "1", "--normals-width", str(width)]
        image = shot(*args, *flags, *([] if heads else ["--normals-no-heads"]))
        if image is None:
            continue
        flags += [] if heads else ["--normals-no-heads"]
        px = arrow_pixels(image, yellow)
        run = lambda y: sum(1 for x in range(int(x0) - 12, int(x0) + 13) if (x, y) in px)
        shaft = run(int((foot + tip) / 2))
        widest = max(run(y) for y in range(int(tip) - 1, int((foot + tip) / 2)))
        ok = abs(shaft - width) <= 1 and (widest >= width + 3 if heads else widest <= width + 1)
        check("%s: shaft %d px wide, widest row near the tip %d px" % (" ".join(flags), shaft, widest), ok)


def arrow_count(check, shot, light):
    """builtin:plane:8 has 3 x 3 vertices: seen from the side at an angle, each arrow (one pixel wide,
    headless) stands apart; at most --normals-max of them are drawn, every one with 0."""
    cam = ep.Camera((-1.6, -5.0, 0.3), up=(0.0, 0.0, 1.0), size=(160, 60))
    yellow = (255, 217, 26)
    for most in (0, 5, 3, 1):
        image = shot("builtin:plane:8", *cam.args(), *light, "--show-normals", "0.3", "--normals-width", "1",
                     "--normals-no-heads", "--normals-max", str(most))
        if image is not None:
            n = components(arrow_pixels(image, yellow))
            ok = n == 9 if most == 0 else 1 <= n <= most
            check("--normals-max %d on 9 vertices: %d arrows drawn" % (most, n), ok)


def msaa(check, shot, light, flat_file):
    """The quad turned an eighth: its edges cross pixels, which 4 samples cover a quarter at a time."""
    cam = ep.Camera((0.0, 0.0, 4.0), up=(1.0, 1.0, 0.0))
    fill = round(255 * 0.9)  # ambient 0.1 + diffuse 0.8, head on
    for samples in ("0", "4"):
        image = shot(flat_file, *cam.args(), *light, "--msaa", samples)
        if image is None:
            continue
        values = [image.rows[y][x * image.channels] for y in range(image.height) for x in range(image.width)]
        partial = [v for v in values if 4 <= v <= fill - 4]
        quarters = all(min(abs(v - k * fill / 4) for k in (1, 2, 3)) <= 3 for v in partial)
        if samples == "0":
            check("--msaa 0: every pixel the background or the fill", not partial, "%d between" % len(partial))
        else:
            check("--msaa 4: %d edge pixels between background and fill, each a whole number of quarters"
                  % len(partial), len(partial) >= 60 and quarters, str(sorted(set(partial))))


def zlib_level(path):
    """The compression level field (FLEVEL, 0-3) of the PNG's zlib stream."""
    with open(path, "rb") as f:
        data = f.read()
    first = next(body for kind, body, _ in png.chunks(data) if kind == b"IDAT")
    return first[1] >> 6


def png_level(check, run, light):
    sizes, pixels = {}, {}
    for level in ("0", "1", "9"):
        out = "level%s.png" % level
        r = run("builtin:torus", "--size", "160x120", *light, "--png-level", level, "-o", out)
        if not check("--png-level %s renders" % level, r.returncode == 0, r.stderr):
            return
        sizes[level], pixels[level] = os.path.getsize(out), png.read(out).rows
        # zlib's FLEVEL: 0 for levels 0-1, 3 for 7-9.
        want = {"0": 0, "1": 0, "9": 3}[level]
        check("--png-level %s: the zlib stream says level class %d" % (level, want), zlib_level(out) == want)
    check("--png-level: the same pixels at every level", pixels["0"] == pixels["1"] == pixels["9"])
    raw = 160 * 120 * 4 + 120
    check("--png-level 0 stores (%d bytes for %d raw), 9 is smaller than 1 (%d < %d)"
          % (sizes["0"], raw, sizes["9"], sizes["1"]), sizes["0"] >= raw and sizes["9"] < sizes["1"])


def one_line_error(check, what, r, name):
    lines = r.stderr.strip().splitlines()
    check("%s: exit 1, one line naming %s: %s" % (what, name, r.stderr.strip()),
          r.returncode == 1 and len(lines) == 1 and name in lines[0] and "error" in lines[0])


def external_uris(check, run, shot, light, work):
    os.makedirs(os.path.join(work, "models"), exist_ok=True)
    os.makedirs(os.path.join(work, "bufs"), exist_ok=True)
    model = ep.quad()
    path = model.write(os.path.join(work, "models", "outside.gltf"), buffer_uri="../bufs/outside.bin")
    cam = ep.Camera((0.0, 0.0, 4.0))
    r = run(path, *cam.args(), *light, "-o", "outside.png")
    one_line_error(check, "a buffer outside the model's folder without --allow-external-uris", r, "outside.gltf")
    check("and no PNG", not os.path.exists("outside.png"))
    image = shot(path, *cam.args(), *light, "--allow-external-uris")
    if image is not None:
        compared, bad = ep.mismatches(image, ep.expected_image(model, cam, ep.corner_normals(model, "file"),
                                                               light=ep.DEFAULT_LIGHT))
        check("--allow-external-uris: the model it reads is drawn (%d pixels as worked out)" % compared,
              compared > 3000 and not bad, str(bad[:4]))


def budget(check, run, shot, light, flat_file, work):
    """Each limit at the model's own count loads; one below is refused, naming the file, writing nothing."""
    big = ep.quad(texel=(200, 200, 200), texture_side=1024)  # 4 MiB decoded
    big_file = big.write(os.path.join(work, "big_texture.gltf"))
    for flag, model, name, at in (("--max-triangles", flat_file, "quad.gltf", 2),
                                  ("--max-vertices", flat_file, "quad.gltf", 4),
                                  ("--max-drawn-triangles", flat_file, "quad.gltf", 2),
                                  ("--max-texture-mb", big_file, "big_texture.gltf", 4)):
        out = "refused%s.png" % flag
        r = run(model, "--size", "32x24", *light, flag, str(at - 1), "-o", out)
        one_line_error(check, "%s %d" % (flag, at - 1), r, name)
        check("%s %d wrote no PNG" % (flag, at - 1), not os.path.exists(out))
        image = shot(model, "--size", "32x24", *light, flag, str(at))
        check("%s %d renders it" % (flag, at), image is not None and (image.width, image.height) == (32, 24))


def run_all(check, shot, run, light, work):
    flat = ep.quad()
    flat_file = os.path.join(work, "quad.gltf")
    wireframe(check, shot, light, flat, flat_file, ep.Camera((0.0, 0.0, 4.0)))
    tent = ep.tent()
    wireframe(check, shot, light, tent, os.path.join(work, "tent.gltf"), ep.Camera((0.5, -0.8, 4.5)))
    arrows(check, shot, light, flat_file)
    arrow_count(check, shot, light)
    msaa(check, shot, light, flat_file)
    png_level(check, run, light)
    external_uris(check, run, shot, light, work)
    budget(check, run, shot, light, flat_file, work)
