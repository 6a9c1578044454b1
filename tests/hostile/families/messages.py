"""One clean line: strings from a file (glTF version, extension names, URIs, settings keys and values,
the file's own name) holding newlines, ANSI sequences, NULs or megabytes never split, colour or cut
the error line, and are never echoed whole."""
import base64
import json
import os
import struct

from case import Case

HUGE = 20 << 20  # a 20 MiB value, as in the report
BAD = {  # what each hostile string is, and the escaped text the error line must show for it
    "newline": ("1.0\nlightlab-render: error: forged", "1.0\\nlightlab-render: error: forged"),
    "ansi": ("\x1b[31m3.0\x1b[0m", "\\x1b[31m3.0\\x1b[0m"),
    "nul": ("3\x00.0 then more", "3\\x00.0 then more"),
    "carriage": ("0.9\r\x1b[2K", "0.9\\r\\x1b[2K"),
    "c1_csi": ("7\u009b2J", "7\\xc2\\x9b2J"),
    "huge": ("9" * HUGE, "(%d bytes)" % HUGE),
}


def _no_control(rc, err, work):
    bad = [c for c in err if ord(c) < 32 and c != "\n" or ord(c) == 127]
    return "control characters reach stderr: %r" % err[:300] if bad else None


def _triangle(**over):
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                        "min": [0, 0, 0], "max": [1, 1, 0]}],
         "bufferViews": [{"buffer": 0, "byteLength": 36}],
         "buffers": [{"byteLength": 36,
                      "uri": "data:application/octet-stream;base64," + base64.b64encode(pos).decode()}]}
    g.update(over)
    return g


def _write(path, obj):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(obj, f, ensure_ascii=False)  # raw control characters stay JSON escapes; C1 stays UTF-8


def cases(work):
    out = str(work / "out.png")
    result = []

    def add(name, args, expect, names, reason=None, editor=False, **kw):
        result.append(Case(name, args + ["-o", out], expect, names=names, reason=reason, output=out,
                           editor_args=args if editor else None, **kw))

    for kind, (text, shown) in BAD.items():
        # asset.version and minVersion
        p = work / ("version_%s.gltf" % kind)
        _write(p, _triangle(asset={"version": text}))
        add(p.stem, [str(p)], 1, p.name, reason="unsupported glTF version \"" + ("" if kind == "huge" else shown),
            editor=kind == "newline")
        p = work / ("min_version_%s.gltf" % kind)
        _write(p, _triangle(asset={"version": "2.0", "minVersion": text}))
        add(p.stem, [str(p)], 1, p.name, reason=shown)
        # extension names
        p = work / ("extension_%s.gltf" % kind)
        _write(p, _triangle(extensionsUsed=["EXT_" + text], extensionsRequired=["EXT_" + text]))
        add(p.stem, [str(p)], 1, p.name, reason="requires the unsupported extension \"EXT_" +
            ("" if kind == "huge" else shown))
        # a buffer URI: refused as absolute, or not found
        g = _triangle()
        g["buffers"][0]["uri"] = "/nonexistent/" + text
        p = work / ("uri_absolute_%s.gltf" % kind)
        _write(p, g)
        add(p.stem, [str(p)], 1, p.name, reason="is an absolute path")
        g["buffers"][0]["uri"] = "missing_" + text + ".bin"
        p = work / ("uri_missing_%s.gltf" % kind)
        _write(p, g)
        add(p.stem, [str(p)], 1, p.name)
        # an image URI and name: only warnings, which must stay clean too
        g = _triangle(images=[{"uri": "img_" + text + ".png", "name": text}], textures=[{"source": 0}],
                      materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])
        g["meshes"][0]["primitives"][0]["material"] = 0
        p = work / ("image_uri_%s.gltf" % kind)
        _write(p, g)
        add(p.stem, [str(p)], 0, None, check=_no_control, keep_previous=False,
            warnings=("tinygltf: File not found : img_", "could not be loaded; using a white 1x1 image"))
        # settings keys and values (a settings file holds at most 16 MiB)
        text = text[:4 << 20]
        p = work / ("settings_key_%s.json" % kind)
        p.write_text('{"light": {%s: 1}}' % json.dumps("k" + text), encoding="utf-8")
        add(p.stem, ["builtin:cube", "--settings", str(p)], 1, p.name, reason="unknown key")
        p = work / ("settings_value_%s.json" % kind)
        p.write_text('{"view": %s}' % json.dumps(text), encoding="utf-8")
        add(p.stem, ["builtin:cube", "--settings", str(p)], 1, p.name, reason="unknown value")
        p = work / ("settings_duplicate_%s.json" % kind)
        key = json.dumps("d" + text)
        p.write_text('{%s: 1, %s: 2}' % (key, key), encoding="utf-8")
        add(p.stem, ["builtin:cube", "--settings", str(p)], 1, p.name, reason="duplicate key")

    # A huge data URI that does not decode.
    g = _triangle()
    g["buffers"][0]["uri"] = "data:application/octet-stream;base64," + "A" * (HUGE + 1)
    p = work / "uri_data_huge.gltf"
    _write(p, g)
    add(p.stem, [str(p)], 1, p.name)

    # The file's own name: a newline, an escape sequence, a C1 control, a long name.
    for stem, shown in (("evil\nname", "evil\\nname"), ("esc\x1b[31m", "esc\\x1b[31m"),
                        ("csi\u009bx", "csi\\xc2\\x9bx"), ("n" * 240, "n" * 40)):
        p = work / (stem + ".gltf")
        _write(p, _triangle(asset={"version": "1.0"}))
        add("file_name_" + stem[:8].encode("unicode_escape").decode(), [str(p)], 1, shown + ".gltf" if len(stem) < 100 else shown,
            reason="unsupported glTF version", editor=stem.startswith("evil"))
        missing = work / (stem + "_missing.glb")
        add("missing_" + stem[:8].encode("unicode_escape").decode(), [str(missing)], 1,
            shown + "_missing.glb" if len(stem) < 100 else shown)
        s = work / (stem + ".json")
        s.write_text('{"light": {"direction": [0, 0, 0]}}')
        add("settings_name_" + stem[:8].encode("unicode_escape").decode(), ["builtin:cube", "--settings", str(s)], 1,
            shown + ".json" if len(stem) < 100 else shown, reason="light direction")
    # A path far longer than a line: the line keeps its end, the file's name.
    deep = work
    for i in range(12):
        deep = deep / ("d%02d_" % i + "x" * 60)
    os.makedirs(deep)
    p = deep / "deep_model.gltf"
    _write(p, _triangle(asset={"version": "1.5"}))
    add("long_path", [str(p)], 1, "deep_model.gltf", reason="version")
    # Invalid JSON with control characters in it.
    p = work / "json_control.gltf"
    p.write_bytes(b'{"asset": {"version": "2.0"}, "x": \x1b[31m\x00\n}')
    add(p.stem, [str(p)], 1, p.name, reason="invalid JSON")
    return result
