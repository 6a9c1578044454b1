"""Bounds the loaders hold every input to: settings JSON nested a megabyte deep (from a file and from a
PNG's settings chunk) refused at once; models below float's normal range drawn, not lost; built-ins held
to the load budget before they are made; buffers whose data does not reach their declared byteLength
refused naming both lengths; an image whose mimeType lies decoded by its bytes, with a warning."""
import base64
import json
import struct
import zlib

import gltf_fixtures as g
import png
from case import Case

SETTINGS_DEPTH = 32  # render/settings: kMaxSettingsJsonDepth
SIZE = ["--size", "160x120"]
BACKGROUND = "0.2,0.4,0.6"
BACKGROUND_RGB = (51, 102, 153)
LIT = (BACKGROUND_RGB, 0.15, 24)  # ambient 0.1 on white is 25.5: a lost or NaN-lit model fails it
# Refusals come before anything is allocated: well under what the unbounded runs took (9.8 GB, 2.1 GB).
REFUSED_MB = 400


def nested_settings(depth, kind):
    inner = "[" * depth + "]" * depth if kind == "arrays" else '{"a":' * depth + "0" + "}" * depth
    return '{"light": %s}' % inner


def settings_png(text):
    """A 1x1 PNG whose tEXt chunk 'lightlab:settings' holds `text`, as LightLab writes its renders."""
    ihdr = png.chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0))
    idat = png.chunk(b"IDAT", zlib.compress(b"\x00\x80\x80\x80\xff"))
    text_chunk = png.chunk(b"tEXt", b"lightlab:settings\x00" + text.encode("latin-1"))
    return png.SIGNATURE + ihdr + text_chunk + idat + png.chunk(b"IEND", b"")


def buffer_models(work):
    """(name, path, expect, reason): buffers declaring more than their data holds, and GLB padding."""
    data = g.floats(g.TRIANGLE_POS)
    (work / "triangle.bin").write_bytes(data)
    out = []

    def gltf(name, buffer, reason="holds"):
        model = g.triangle_model()
        model["buffers"] = [buffer]
        out.append((name, g.write_gltf(work / (name + ".gltf"), model), 1, reason))

    def glb(name, declared, binary, expect, reason=None):
        model = g.triangle_model()
        model["buffers"] = [{"byteLength": declared}]
        path = work / (name + ".glb")
        path.write_bytes(g.glb_bytes(json.dumps(model), binary))
        out.append((name, str(path), expect, reason))

    # 2^40 is past any file the loader reads (refused from the JSON alone); the others name both lengths.
    for name, declared in (("2e40", 1 << 40), ("2e31", (1 << 31) - 1), ("plus_one", len(data) + 1)):
        reason = "larger than any file" if declared > 1 << 31 else "holds"
        gltf("data_uri_" + name, {"byteLength": declared, "uri": g.data_uri(data)}, reason)
        gltf("external_" + name, {"byteLength": declared, "uri": "triangle.bin"}, reason)
        glb("glb_" + name, declared, data, 1, reason)
    gltf("data_uri_declares_less", {"byteLength": len(data) - 4, "uri": g.data_uri(data)})
    glb("glb_without_bin", 36, b"", 1, "no BIN chunk")
    # The BIN chunk may be up to 3 bytes longer than byteLength (its 4-byte padding): not an error.
    glb("glb_padding_3", len(data) + 1, data + b"\0", 0)  # 37 declared, the chunk padded to 40
    glb("glb_exact", len(data), data, 0)
    return out


def mime_model(work, name, declared, embed):
    """The textured triangle whose texture is an orange PNG declared `declared`: in a GLB's bufferView
    (`embed` "bufferView") or as a data URI with that media type ("data_uri")."""
    texture = g.png_bytes(4, 4, (200, 120, 40, 255))
    model = g.triangle_model(textured=True)
    if embed == "data_uri":
        model["images"] = [{"uri": "data:%s;base64,%s" % (declared, base64.b64encode(texture).decode())}]
        return g.write_gltf(work / (name + ".gltf"), model)
    geometry = g.floats(g.TRIANGLE_POS) + g.floats(g.TRIANGLE_UV)
    binary = geometry + texture
    model["bufferViews"].append({"buffer": 0, "byteOffset": len(geometry), "byteLength": len(texture)})
    model["images"] = [{"bufferView": 2, "mimeType": declared}]
    model["buffers"] = [{"byteLength": len(binary)}]
    path = work / (name + ".glb")
    path.write_bytes(g.glb_bytes(json.dumps(model), binary))
    return str(path)


def orange_with_warning(picture):
    """check(): the warning names the declared type, and the middle of the picture is the texture's orange
    (lit head-on: 0.9 x (200, 120, 40)), not the white a failed decode falls back to."""
    def check(rc, stderr, work):
        if "is declared" not in stderr or "decoded as PNG" not in stderr:
            return "no warning about the declared mimeType: %r" % stderr[:300]
        w, h, ch, rows, _ = png.decode((work / picture).read_bytes())
        r, gr, b = rows[h // 2][(w // 2) * ch:(w // 2) * ch + 3]
        if not (abs(r - 180) <= 6 and abs(gr - 108) <= 6 and abs(b - 36) <= 6):
            return "the texture's middle is %r, expected about (180, 108, 36)" % ((r, gr, b),)
        return None
    return check


def cases(work):
    result = []
    out = str(work / "out.png")
    o = ["-o", out] + SIZE
    # 1. Settings JSON a megabyte deep, in a settings file and in a PNG's settings chunk.
    for kind in ("arrays", "objects"):
        text = nested_settings(500000 if kind == "arrays" else 200000, kind)
        path = work / ("deep_settings_%s.json" % kind)
        path.write_text(text)
        result.append(Case(path.stem, ["builtin:cube", "--settings", str(path)] + o, 1, names=path.name,
                           reason="deeper than %d" % SETTINGS_DEPTH, output=out, max_mb=REFUSED_MB,
                           max_seconds=20))
        shot = work / ("deep_settings_%s.png" % kind)
        shot.write_bytes(settings_png(text))
        result.append(Case(shot.stem + "_png", ["builtin:cube", "--settings", str(shot)] + o, 1, names=shot.name,
                           reason="deeper than %d" % SETTINGS_DEPTH, output=out, max_mb=REFUSED_MB,
                           max_seconds=20))
    unterminated = work / "unterminated_settings.json"
    unterminated.write_text('{"light": ' + "[" * 1000000)
    result.append(Case("unterminated_settings", ["builtin:cube", "--settings", str(unterminated)] + o, 1,
                       names=unterminated.name, reason="deeper than", output=out, max_mb=REFUSED_MB))
    shallow = work / "shallow_settings.png"  # within the bound, from a PNG: still read
    shallow.write_bytes(settings_png(json.dumps({"light": {"direction": [0, 0, -1]}})))
    result.append(Case("settings_png_within_bound", ["builtin:cube", "--settings", str(shallow)] + o, 0, output=out))
    # 2. Models too small for float's normal range: drawn, lit, as their unit-size twin is.
    for radius in ("1e-32", "1e-38", "1e-40", "1e-44", "1e0"):
        model = g.write_sphere_gltf(work / ("sphere_%s.gltf" % radius), float(radius))
        pic = str(work / ("sphere_%s.png" % radius))
        # Below float's smallest normal value (1.2e-38) the file itself has lost precision: said once. At
        # 1e-44 only a few bits are left, so the poles' triangles collapse and the editor names them.
        subnormal = ("has subnormal positions",) if float(radius) < 1.2e-38 else ()
        editor = subnormal + ("+Z fallback normal",) if radius == "1e-44" else subnormal
        result.append(Case("tiny_sphere_" + radius, [model, "-o", pic, "--background", BACKGROUND] + SIZE, 0,
                           output=pic, lit=LIT, warnings=subnormal, editor_warnings=editor,
                           editor_args=[model] if radius == "1e-44" else None))
    # 3. Built-ins over the load budget: refused from the size asked for, before anything is made.
    for name, extra in (("sphere_20M_arrows", ["builtin:sphere:20000000", "--show-normals", "0.1"]),
                        ("torus_20M_accuracy", ["builtin:torus:20000000", "--accuracy"]),
                        ("icosphere_20M", ["builtin:icosphere:20000000"]),
                        ("plane_20M", ["builtin:plane:20000000"])):
        result.append(Case("builtin_" + name, extra + o, 1, names=extra[0], reason="over the budget",
                           output=out, max_mb=REFUSED_MB))
    result.append(Case("builtin_lowered_budget", ["builtin:sphere:200000", "--max-triangles", "100000"] + o, 1,
                       names="builtin:sphere:200000", reason="--max-triangles", output=out, max_mb=REFUSED_MB))
    result.append(Case("builtin_within_budget", ["builtin:sphere:2000000"] + o, 0, output=out))
    # 4. Buffers whose data does not reach their byteLength (and the GLB padding that is allowed).
    for name, path, expect, reason in buffer_models(work):
        result.append(Case("buffer_" + name, [path] + o, expect, names=path.split("/")[-1], reason=reason,
                           output=out, max_mb=REFUSED_MB))
    # 5. A PNG texture declared image/jpeg: decoded by its bytes, with a warning.
    for embed in ("bufferView", "data_uri"):
        name = "png_declared_jpeg_" + embed
        model = mime_model(work, name, "image/jpeg", embed)
        pic = name + ".png"
        result.append(Case(name, [model, "-o", str(work / pic), "--light-dir", "0,0,-1"] + SIZE, 0,
                           output=str(work / pic), check=orange_with_warning(pic),
                           warnings=('is declared "image/jpeg" but its bytes are a PNG',),
                           editor_args=[model] if embed == "bufferView" else None))
    return result
