"""Writers for the loader families' fixtures: glTF and GLB files, PNG and JPEG images, all generated."""
import base64
import json
import math
import struct
import zlib

import png

# A triangle facing +Z that fills much of the default camera's view, with texture coordinates.
TRIANGLE_POS = [-1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 0.0, 1.0, 0.0]
TRIANGLE_UV = [0.0, 1.0, 1.0, 1.0, 0.5, 0.0]


def data_uri(data, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode())


def floats(values):
    return struct.pack("<%df" % len(values), *values)


def triangle_model(textured=False, extra_accessors=0):
    """A one-triangle glTF (dict) whose buffer 0 is embedded; TEXCOORD_0 and a material when textured."""
    data = floats(TRIANGLE_POS) + floats(TRIANGLE_UV)
    attributes = {"POSITION": 0}
    model = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": attributes}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [-1, -1, 0], "max": [1, 1, 0]}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
        "buffers": [{"byteLength": len(data), "uri": data_uri(data)}],
    }
    if textured:
        attributes["TEXCOORD_0"] = 1
        model["accessors"].append({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"})
        model["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": 24})
        model["meshes"][0]["primitives"][0]["material"] = 0
        model["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        model["textures"] = [{"source": 0}]
        model["images"] = []
    return model


def write_gltf(path, model):
    path.write_text(json.dumps(model))
    return str(path)


def glb_bytes(json_text, binary=b""):
    body = json_text.encode() if isinstance(json_text, str) else json_text
    body += b" " * (-len(body) % 4)
    chunks = struct.pack("<II", len(body), 0x4E4F534A) + body
    if binary:
        binary += b"\0" * (-len(binary) % 4)
        chunks += struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def png_bytes(width, height, rgba=(200, 120, 40, 255)):
    """An RGBA PNG of one colour, compressed row by row so a huge declared size stays a small file."""
    comp = zlib.compressobj(9)
    row = b"\x00" + bytes(rgba) * width
    parts = [comp.compress(row) for _ in range(height)]
    idat = b"".join(parts) + comp.flush()
    return (png.SIGNATURE + png.chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            png.chunk(b"IDAT", idat) + png.chunk(b"IEND", b""))


def grey_png_bytes(width, height, level=180):
    """A grey PNG: a quarter of the RGBA one's work to write, for the very large sizes."""
    comp = zlib.compressobj(9)
    row = b"\x00" + bytes([level]) * width
    idat = b"".join(comp.compress(row) for _ in range(height)) + comp.flush()
    return (png.SIGNATURE + png.chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
            png.chunk(b"IDAT", idat) + png.chunk(b"IEND", b""))


def png_header_only(width, height):
    """A PNG signature and IHDR declaring any size, with no image data after it."""
    return png.SIGNATURE + png.chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))


def jpeg_bytes(width, height):
    """A baseline greyscale JPEG of mid grey: every 8x8 block is a zero DC difference and an end of block,
    two bits each, with one-code Huffman tables, so any declared size is a small file."""
    def seg(marker, body):
        return b"\xff" + bytes([marker]) + struct.pack(">H", len(body) + 2) + body
    dqt = seg(0xDB, b"\x00" + b"\x01" * 64)
    sof = seg(0xC0, struct.pack(">BHHB", 8, height, width, 1) + b"\x01\x11\x00")
    one_code = b"\x01" + b"\x00" * 15  # one code of length 1
    dht = seg(0xC4, b"\x00" + one_code + b"\x00") + seg(0xC4, b"\x10" + one_code + b"\x00")
    sos = seg(0xDA, b"\x01\x01\x00\x00\x3f\x00")
    blocks = ((width + 7) // 8) * ((height + 7) // 8)
    nbits = 2 * blocks
    data = b"\x00" * (nbits // 8)
    if nbits % 8:
        data += bytes([(1 << (8 - nbits % 8)) - 1])  # pad the last byte with ones
    return b"\xff\xd8" + dqt + sof + dht + sos + data + b"\xff\xd9"


def uv_sphere(radius, offset, rings=16, segments=32):
    """UV sphere positions (float32-rounded by struct) and triangle indices."""
    pos = []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2.0 * math.pi * s / segments
            pos.append((offset[0] + radius * math.sin(theta) * math.cos(phi),
                        offset[1] + radius * math.cos(theta),
                        offset[2] + radius * math.sin(theta) * math.sin(phi)))
    idx = []
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b = a + segments + 1
            # Counter-clockwise seen from outside.
            idx += [a, a + 1, b, a + 1, b + 1, b]
    return pos, idx


def write_sphere_gltf(path, radius=1.0, offset=(0.0, 0.0, 0.0), node_scale=None, normals=None):
    """The UV sphere as a .gltf at `path` (a pathlib.Path) with its buffer in a .bin beside it; a node
    scale and NORMALs (normals(p) for each position) when given."""
    pos, idx = uv_sphere(radius, offset)
    blob = b"".join(struct.pack("<3f", *p) for p in pos)
    idx_bytes = b"".join(struct.pack("<I", i) for i in idx)
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(blob)},
             {"buffer": 0, "byteOffset": len(blob), "byteLength": len(idx_bytes)}]
    data = blob + idx_bytes
    f32 = [struct.unpack("<3f", struct.pack("<3f", *p)) for p in pos]
    lo = [min(p[i] for p in f32) for i in range(3)]
    hi = [max(p[i] for p in f32) for i in range(3)]
    accessors = [{"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3", "min": lo, "max": hi},
                 {"bufferView": 1, "componentType": 5125, "count": len(idx), "type": "SCALAR"}]
    attributes = {"POSITION": 0}
    if normals is not None:
        nb = b"".join(struct.pack("<3f", *normals(p)) for p in pos)
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(nb)})
        data += nb
        accessors.append({"bufferView": 2, "componentType": 5126, "count": len(pos), "type": "VEC3"})
        attributes["NORMAL"] = 2
    node = {"mesh": 0}
    if node_scale is not None:
        node["scale"] = [node_scale] * 3
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [node],
           "meshes": [{"primitives": [{"attributes": attributes, "indices": 1}]}],
           "accessors": accessors, "bufferViews": views,
           "buffers": [{"byteLength": len(data), "uri": path.stem + ".bin"}]}
    (path.parent / (path.stem + ".bin")).write_bytes(data)
    path.write_text(json.dumps(doc))
    return str(path)
