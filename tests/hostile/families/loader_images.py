"""Texture decoding: only PNG and JPEG are decoded, the declared size checked first; every other format,
every truncated or corrupt file, is a warning and a white texture (exit 0, the model drawn lit)."""
import struct
import zlib

import gltf_fixtures as g
import png
from case import Case

# Drawn on a background of a colour no texture here has, so a black speckle on the model shows.
BACKGROUND, BACKGROUND_RGB = "0.2,0.4,0.6", (51, 102, 153)
LIT = (BACKGROUND_RGB, 0.05, 20)
ORANGE = (200, 120, 40, 255)  # gltf_fixtures.png_bytes's colour
HEAD_ON = 0.1 + 0.8  # the default ambient and diffuse intensities, the light along the normal (cos 1)


def head_on(rgb):
    """A texture colour lit head-on, as the shader computes it (no sRGB conversion on either side)."""
    return tuple(round(c * HEAD_ON) for c in rgb[:3])


def shows(rgb):
    """Lit head-on, the texture's own colour and nothing as bright as a white fallback (255 lit is 230)."""
    return (BACKGROUND_RGB, 0.05, 20, 220, head_on(rgb))


def foreign_images():
    """name -> bytes of images that are not PNG or JPEG, or are broken ones."""
    ppm16 = b"P6\n2048 2048\n65535\n" + b"\x7f" * 64  # 83 bytes declaring 2048x2048 at 16 bits
    good_png = g.png_bytes(64, 64)
    idat_at = good_png.index(b"IDAT")
    bad_crc = bytearray(good_png)
    bad_crc[idat_at + 6] ^= 0xFF
    jpeg = g.jpeg_bytes(256, 256)
    return {
        "ppm16_2048_in_83_bytes": ppm16,
        "pnm_p5_truncated": b"P5\n512 512\n255\n" + b"\x80" * 1000,
        "pnm_p6_header_5gb": b"P6\n40000 40000\n255\n" + b"\x10" * 100,
        "pbm_p4": b"P4\n16 16\n" + b"\xaa" * 32,
        "pam_p7": b"P7\nWIDTH 4\nHEIGHT 4\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n" + b"\x40" * 64,
        "tga_header_5gb": struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 40000, 40000, 32, 8),
        "tga_rle": struct.pack("<BBBHHBHHHHBB", 0, 0, 10, 0, 0, 0, 0, 0, 64, 64, 24, 0) + b"\xff\x10\x20\x30",
        "bmp": b"BM" + struct.pack("<IHHIIiiHHIIiiII", 70, 0, 0, 54, 40, 30000, 30000, 1, 32, 0, 0, 0, 0, 0, 0),
        "gif": b"GIF89a" + struct.pack("<HHBBB", 16, 16, 0, 0, 0) + b";",
        "webp": b"RIFF" + struct.pack("<I", 20) + b"WEBPVP8 " + b"\0" * 12,
        "hdr": b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 30000 +X 30000\n" + b"\0" * 16,
        "psd": b"8BPS\x00\x01" + b"\0" * 20,
        "ktx2": b"\xabKTX 20\xbb\r\n\x1a\n" + b"\0" * 40,
        "dds": b"DDS " + b"\0" * 124,
        "random_bytes": bytes((i * 7919) % 251 for i in range(300)),
        "one_byte": b"\x89",
        "png_signature_only": good_png[:8],
        "png_header_only_16384": g.png_header_only(16384, 16384),
        "png_truncated_in_idat": good_png[:idat_at + 40],
        "png_without_iend": good_png[:-12],
        "png_bad_crc": bytes(bad_crc),
        "png_declares_0x0": g.png_header_only(0, 0) + good_png[33:],
        "png_declares_20000": g.png_header_only(20000, 20000),
        "png_declares_2_to_31": g.png_header_only(2 ** 31 - 1, 1),
        "png_garbage_idat": good_png[:33] + png.chunk(b"IDAT", b"\x78\x9c" + b"\xff" * 200) + png.chunk(b"IEND", b""),
        "png_short_idat": good_png[:33] + png.chunk(b"IDAT", zlib.compress(b"\0" * 100)) + png.chunk(b"IEND", b""),
        "jpeg_truncated": jpeg[:len(jpeg) // 3],
        "jpeg_header_only": jpeg[:200],
        "jpeg_declares_0_height": g.jpeg_bytes(64, 0),
        "jpeg_declares_30000": g.jpeg_bytes(30000, 30000)[:400],
        "jpeg_soi_only": b"\xff\xd8\xff",
        "jpeg_eoi_only": b"\xff\xd8\xff\xd9",
    }


def textured(work, name, image, by="uri", mime=None):
    model = g.triangle_model(textured=True)
    entry = {"name": name}
    if by == "uri":
        (work / (name + ".img")).write_bytes(image)
        entry["uri"] = name + ".img"
    elif by == "data":
        entry["uri"] = g.data_uri(image, mime or "image/png")
        if mime:
            entry["mimeType"] = mime  # the same claim in the image's own field
    model["images"].append(entry)
    return g.write_gltf(work / (name + ".gltf"), model)


def textured_glb(work, name, image, mime):
    """The image in the GLB's binary chunk, through a bufferView, as exporters write it."""
    geometry = g.floats(g.TRIANGLE_POS) + g.floats(g.TRIANGLE_UV)
    model = g.triangle_model(textured=True)
    model["buffers"] = [{"byteLength": len(geometry) + len(image)}]
    model["bufferViews"].append({"buffer": 0, "byteOffset": len(geometry), "byteLength": len(image)})
    model["images"].append({"name": name, "bufferView": 2, "mimeType": mime})
    import json
    path = work / (name + ".glb")
    path.write_bytes(g.glb_bytes(json.dumps(model), geometry + image))
    return str(path)


def cases(work):
    out = str(work / "out.png")
    small = ["--size", "200x150", "--background", BACKGROUND, "-o", out]
    undecoded = ("could not be decoded",)
    result = []
    for i, (name, image) in enumerate(foreign_images().items()):
        model = textured(work, name, image)
        result.append(Case(name, [model] + small, 0, output=out, lit=LIT, warnings=undecoded,
                           editor_args=[model] if i % 5 == 0 else None))
    # The same kinds embedded as data URIs and in a GLB's binary chunk.
    # Each declared by the type its bytes start as (the claims that lie come below).
    for name in ("ppm16_2048_in_83_bytes", "pnm_p5_truncated", "png_truncated_in_idat", "jpeg_truncated", "bmp"):
        image = foreign_images()[name]
        mime = "image/jpeg" if image.startswith(b"\xff\xd8") else "image/png"
        model = textured(work, "data_" + name, image, by="data", mime=mime)
        result.append(Case("data_uri_" + name, [model] + small, 0, output=out, lit=LIT, warnings=undecoded))
        glb = textured_glb(work, "glb_" + name, image, mime)
        result.append(Case("glb_" + name, [glb] + small, 0, output=out, lit=LIT, warnings=undecoded,
                           editor_args=[glb] if name == "bmp" else None))
    # A mime type that lies does not matter: the bytes decide. The texture's own colour shows, lit head-on
    # (mid grey 128 as 115, the orange PNG as 180,108,36), never the white of an undecoded one.
    head = ["--light-dir", "0,0,-1"]
    orange_png, grey_jpeg = g.png_bytes(64, 64, ORANGE), g.jpeg_bytes(64, 64)
    lies = (("jpeg_named_png", textured(work, "jpeg_called_png", grey_jpeg, by="data", mime="image/png"), 128),
            ("png_named_jpeg", textured(work, "png_called_jpeg", orange_png, by="data", mime="image/jpeg"), ORANGE),
            ("glb_jpeg_declared_png", textured_glb(work, "glb_jpeg_declared_png", grey_jpeg, "image/png"), 128),
            ("glb_png_declared_jpeg", textured_glb(work, "glb_png_declared_jpeg", orange_png, "image/jpeg"),
             ORANGE))
    for name, model, colour in lies:
        rgb = colour if isinstance(colour, tuple) else (colour,) * 3
        declared = "is declared \"%s\" but its bytes are a %s" % (
            ("image/png", "JPEG") if "jpeg_named" in name or "jpeg_declared" in name else ("image/jpeg", "PNG"))
        result.append(Case(name, [model] + head + small, 0, output=out, lit=shows(rgb), warnings=(declared,),
                           editor_args=[model] if name == "glb_png_declared_jpeg" else None))
    # Good images decode and draw; huge declared sizes are decoded reduced, quickly and in little memory.
    goods = {"png_64": (g.png_bytes(64, 64), ORANGE), "jpeg_256": (g.jpeg_bytes(256, 256), (128,) * 3),
             "jpeg_16384": (g.jpeg_bytes(16384, 16384), (128,) * 3),
             "png_16384_grey": (g.grey_png_bytes(16384, 16384), (180,) * 3),
             "png_9000x3": (g.png_bytes(9000, 3), ORANGE)}
    for name, (image, colour) in goods.items():
        model = textured(work, name, image)
        big = "16384" in name or "9000" in name
        result.append(Case(name, [model] + head + small, 0, output=out, lit=shows(colour),
                           max_seconds=30 if big else 60, max_mb=1024 if big else 2048,
                           warnings=("decoded at 1/",) if big else (),
                           editor_args=[model] if name == "png_9000x3" else None))
    return result
