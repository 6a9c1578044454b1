"""What lightlab-render must draw, worked out here from the definitions rather than from the renderer:
small glTF models written with known geometry, a pinhole camera (glm's lookAt and perspective), a ray
cast per pixel centre, vertex normals by each weighting, the normal matrix, and the seed's lighting
equation with each view mode and the sRGB curve. The CLI flag tests compare rendered pixels with it."""
import base64
import json
import math
import struct
import zlib

import png


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def scale(a, k):
    return tuple(x * k for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(dot(a, a))
    return scale(a, 1.0 / n) if n > 0 else (0.0, 0.0, 1.0)


def angle(a, b):
    return math.atan2(math.sqrt(dot(cross(a, b), cross(a, b))), dot(a, b))


# ---- models -----------------------------------------------------------------------------------------

class Model:
    """One mesh: positions, optional file normals, triangles (index triples), a base colour, a node
    scale, double-sidedness and an optional one-colour texture (sRGB bytes)."""

    def __init__(self, positions, triangles, normals=None, color=(1, 1, 1), node_scale=(1, 1, 1),
                 double_sided=False, texel=None, texture_side=4):
        self.positions, self.triangles, self.normals = positions, triangles, normals
        self.color, self.node_scale, self.double_sided = color, node_scale, double_sided
        self.texel, self.texture_side = texel, texture_side

    def write(self, path, buffer_uri=None):
        """Writes a .gltf with the buffer as a data URI, or at `buffer_uri` (relative to the file)."""
        blob, views, accessors, attrs = b"", [], [], {}

        def add_view(data, target):
            nonlocal blob
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
            blob += data + b"\0" * (-len(data) % 4)
            return len(views) - 1

        def add_vec(name, vecs, kind):
            flat = [c for v in vecs for c in v]
            acc = {"bufferView": add_view(struct.pack("<%df" % len(flat), *flat), 34962),
                   "componentType": 5126, "count": len(vecs), "type": kind}
            if name == "POSITION":
                acc["min"] = [min(v[i] for v in vecs) for i in range(3)]
                acc["max"] = [max(v[i] for v in vecs) for i in range(3)]
            accessors.append(acc)
            attrs[name] = len(accessors) - 1

        add_vec("POSITION", self.positions, "VEC3")
        if self.normals:
            add_vec("NORMAL", self.normals, "VEC3")
        material = {"pbrMetallicRoughness": {"baseColorFactor": list(self.color) + [1]},
                    "doubleSided": self.double_sided}
        gltf = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                "nodes": [{"mesh": 0, "scale": list(self.node_scale)}], "materials": [material]}
        if self.texel is not None:
            add_vec("TEXCOORD_0", [(0.5 * (p[0] + 1), 0.5 * (1 - p[1])) for p in self.positions], "VEC2")
            side = self.texture_side
            rows = b"".join(b"\0" + bytes(self.texel) * side for _ in range(side))
            image = (png.SIGNATURE + png.chunk(b"IHDR", struct.pack(">IIBBBBB", side, side, 8, 2, 0, 0, 0))
                     + png.chunk(b"IDAT", zlib.compress(rows)) + png.chunk(b"IEND", b""))
            gltf["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(image).decode()}]
            gltf["textures"] = [{"source": 0}]
            material["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
        flat = [i for t in self.triangles for i in t]
        accessors.append({"bufferView": add_view(struct.pack("<%dI" % len(flat), *flat), 34963),
                          "componentType": 5125, "count": len(flat), "type": "SCALAR"})
        gltf["meshes"] = [{"primitives": [{"attributes": attrs, "indices": len(accessors) - 1,
                                           "material": 0}]}]
        gltf["bufferViews"], gltf["accessors"] = views, accessors
        if buffer_uri:
            with open(path.rsplit("/", 1)[0] + "/" + buffer_uri if "/" in path else buffer_uri, "wb") as f:
                f.write(blob)
            uri = buffer_uri
        else:
            uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
        gltf["buffers"] = [{"byteLength": len(blob), "uri": uri}]
        with open(path, "w") as f:
            json.dump(gltf, f)
        return path


def quad(z_normal=None, half=(1.0, 1.0), **kw):
    """The square (or rectangle) z = 0 facing +Z; `z_normal` overrides its file normals."""
    hx, hy = half
    pos = [(-hx, -hy, 0.0), (hx, -hy, 0.0), (hx, hy, 0.0), (-hx, hy, 0.0)]
    normals = [z_normal or (0.0, 0.0, 1.0)] * 4
    return Model(pos, [(0, 1, 2), (0, 2, 3)], normals, **kw)


def tent(height=1.0, split=False):
    """Two rectangles meeting at a ridge along Y at x = 0, z = height, each sloping down to z = 0 at
    x = -1 and x = 1. Shared ridge vertices, or (`split`) each side its own, with flat file normals.
    Each ridge vertex has one triangle on one side and two on the other."""
    a, b, c, d = (-1, -1, 0), (0, -1, height), (0, 1, height), (-1, 1, 0)
    e, f = (1, -1, 0), (1, 1, 0)
    left, right = unit((-height, 0, 1)), unit((height, 0, 1))
    if not split:
        pos = [a, b, c, d, e, f]
        return Model(pos, [(0, 1, 2), (0, 2, 3), (1, 4, 5), (1, 5, 2)], None)
    pos = [a, b, c, d, b, e, f, c]
    normals = [left] * 4 + [right] * 4
    return Model(pos, [(0, 1, 2), (0, 2, 3), (4, 5, 6), (4, 6, 7)], normals)


# ---- normals ----------------------------------------------------------------------------------------

def face_normal(model, tri):
    p = [model.positions[i] for i in tri]
    return unit(cross(sub(p[1], p[0]), sub(p[2], p[0])))


def corner_normals(model, mode, weighting="uniform", weld=False, crease=180.0):
    """Object-space normal of each corner of each triangle: the file's, the face's, or the sum over the
    faces at the (welded) vertex, each weighted as named, leaving out faces more than `crease` degrees
    from the corner's own."""
    if mode == "file" and model.normals:
        return [[unit(model.normals[i]) for i in t] for t in model.triangles]
    faces = [face_normal(model, t) for t in model.triangles]
    if mode == "face":
        return [[n] * 3 for n in faces]
    key = (lambda i: model.positions[i]) if weld else (lambda i: i)
    around = {}
    for f, t in enumerate(model.triangles):
        p = [model.positions[i] for i in t]
        for k, i in enumerate(t):
            u, v = sub(p[(k + 1) % 3], p[k]), sub(p[(k + 2) % 3], p[k])
            area2 = math.sqrt(dot(cross(u, v), cross(u, v)))
            w = {"uniform": 1.0, "area": area2, "angle": angle(u, v)}[weighting]
            around.setdefault(key(i), []).append((f, w))
    cos_crease = math.cos(math.radians(crease))
    out = []
    for f, t in enumerate(model.triangles):
        corners = []
        for i in t:
            total = (0.0, 0.0, 0.0)
            for g, w in around[key(i)]:
                if crease >= 180.0 or dot(faces[f], faces[g]) >= cos_crease:
                    total = add(total, scale(faces[g], w))
            corners.append(unit(total))
        out.append(corners)
    return out


def to_world(n, node_scale, matrix):
    """A normal through the node's scale: the inverse transpose, or the seed's world matrix."""
    k = node_scale if matrix == "world" else tuple(1.0 / s for s in node_scale)
    return unit(tuple(a * b for a, b in zip(n, k)))


# ---- camera and picture -----------------------------------------------------------------------------

class Camera:
    """glm::lookAt and glm::perspective for a W x H picture, row 0 at the top."""

    def __init__(self, eye, target=(0, 0, 0), up=(0, 1, 0), fov=45.0, size=(96, 72)):
        self.eye, self.target, self.up, self.fov = eye, target, up, fov
        self.w, self.h = size
        self.f = unit(sub(target, eye))
        self.s = unit(cross(self.f, up))
        self.u = cross(self.s, self.f)
        self.t = math.tan(math.radians(fov) / 2)
        self.aspect = self.w / self.h

    def args(self):
        """The command line that sets this camera."""
        text = lambda v: ",".join(repr(float(c)) for c in v)
        return ["--camera-eye", text(self.eye), "--camera-target", text(self.target), "--camera-up",
                text(self.up), "--fov", repr(float(self.fov)), "--size", "%dx%d" % (self.w, self.h)]

    def ray(self, x, y):
        nx, ny = 2 * x / self.w - 1, 1 - 2 * y / self.h
        return unit(add(self.f, add(scale(self.s, nx * self.t * self.aspect), scale(self.u, ny * self.t))))

    def project(self, p):
        """(x, y) in pixels of a world point."""
        d = sub(p, self.eye)
        z = dot(d, self.f)
        nx, ny = dot(d, self.s) / (z * self.t * self.aspect), dot(d, self.u) / (z * self.t)
        return ((nx + 1) * self.w / 2, (1 - ny) * self.h / 2)


def world_triangles(model):
    sc = model.node_scale
    pos = [tuple(a * b for a, b in zip(p, sc)) for p in model.positions]
    return [[pos[i] for i in t] for t in model.triangles]


def hit(tris, origin, d):
    """(triangle, barycentrics (b0, b1, b2), front facing) of the nearest hit, or None."""
    best = None
    for k, (p0, p1, p2) in enumerate(tris):
        e1, e2 = sub(p1, p0), sub(p2, p0)
        q = cross(d, e2)
        det = dot(e1, q)
        if abs(det) < 1e-12:
            continue
        s = sub(origin, p0)
        u = dot(s, q) / det
        r = cross(s, e1)
        v = dot(d, r) / det
        t = dot(e2, r) / det
        if u < 0 or v < 0 or u + v > 1 or t <= 0 or (best and t >= best[0]):
            continue
        best = (t, k, (1 - u - v, u, v), dot(cross(e1, e2), d) < 0)
    return best and best[1:]


def light_factor(n, light, view):
    """The seed's equation (shaders/lighting_common.glsl's definition, written out here): the light
    factor, or the raw quantity for the cosine, normals and bands views."""
    if view == "normals":
        return tuple(0.5 * c + 0.5 for c in n)
    cos = dot(n, scale(unit(light["dir"]), -1))
    if view == "bands":
        if cos <= 0:
            return (0.0,) * 3
        return ((min(math.floor(cos * 10), 9) + 0.5) / 10,) * 3
    cos = max(0.0, cos)
    ambient = scale(light["color"], light["ambient"])
    diffuse = scale(light["color"], light["diffuse"] * cos)
    return {"combined": add(ambient, diffuse), "ambient": ambient, "diffuse": diffuse,
            "cosine": (cos,) * 3}[view]


def srgb_encode(c):
    return 12.92 * c if c < 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055


def srgb_decode(c):
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


DEFAULT_LIGHT = {"dir": (0.0, 0.0, -1.0), "color": (1.0, 1.0, 1.0), "ambient": 0.1, "diffuse": 0.8}


def expected_pixel(model, corners, camera, x, y, light, view="combined", shading="fragment", srgb=False,
                   background=(0, 0, 0, 1), matrix="inverse-transpose", tris=None):
    """RGBA (0..1) at picture point (x, y): the nearest surface lit, or the background."""
    h = hit(tris or world_triangles(model), camera.eye, camera.ray(x, y))
    if not h:
        return tuple(background)
    k, b, front = h
    world = [to_world(n, model.node_scale, matrix) for n in corners[k]]
    sign = 1.0 if front or not model.double_sided else -1.0
    if not front and not model.double_sided:
        return tuple(background)
    if shading == "vertex" and view != "normals":
        lights = [light_factor(scale(n, sign), light, view) for n in world]
        factor = tuple(sum(b[i] * lights[i][c] for i in range(3)) for c in range(3))
    else:
        n = unit(tuple(sum(b[i] * world[i][c] for i in range(3)) for c in range(3)))
        factor = light_factor(scale(n, sign), light, view)
    surface = model.color
    if model.texel is not None:
        texel = [v / 255 for v in model.texel]
        surface = tuple(s * (srgb_decode(t) if srgb else t) for s, t in zip(surface, texel))
    raw = view in ("normals", "cosine", "bands")
    color = [min(1.0, max(0.0, f if raw else f * s)) for f, s in zip(factor, surface)]
    if srgb:
        color = [srgb_encode(c) for c in color]
    return tuple(color) + (1.0,)


def expected_image(model, camera, corners, **kw):
    """Per pixel the expected RGBA bytes, or None where the pixel is not decided to the tolerance: the
    value changes within a quarter pixel of its centre (an edge, a band's boundary)."""
    tris = world_triangles(model)
    out = []
    for y in range(camera.h):
        row = []
        for x in range(camera.w):
            vals = [expected_pixel(model, corners, camera, x + 0.5 + dx, y + 0.5 + dy, tris=tris, **kw)
                    for dx, dy in ((0, 0), (-0.25, -0.25), (0.25, -0.25), (-0.25, 0.25), (0.25, 0.25))]
            px = [round(255 * c) for c in vals[0]]
            steady = all(abs(255 * (a - b)) <= 1.0 for v in vals[1:] for a, b in zip(v, vals[0]))
            row.append(px if steady else None)
        out.append(row)
    return out


def mismatches(image, expected, tolerance=2):
    """(pixels compared, list of (x, y, got, want) beyond the tolerance) of a png.Image."""
    bad, compared, c = [], 0, image.channels
    for y, (row, want_row) in enumerate(zip(image.rows, expected)):
        for x, want in enumerate(want_row):
            if want is None:
                continue
            got = list(row[x * c:(x + 1) * c])
            compared += 1
            if any(abs(g - w) > tolerance for g, w in zip(got, want)):
                bad.append((x, y, got, want))
    return compared, bad


def differing(a, b, margin=8):
    """Pixels decided in both expectations where they differ by more than `margin`."""
    return sum(1 for ra, rb in zip(a, b) for p, q in zip(ra, rb)
               if p is not None and q is not None and max(abs(s - t) for s, t in zip(p, q)) > margin)
