"""What the hostile tests check in a PNG that lightlab-render wrote, over tests/pylib/png.py."""
import struct
import zlib

import png


def sentinel_png():
    """A valid 1x1 PNG, written where a failed run's output would go."""
    return (png.SIGNATURE + png.chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)) +
            png.chunk(b"IDAT", zlib.compress(b"\x00\x12\x34\x56")) + png.chunk(b"IEND", b""))


def problem(data):
    try:
        png.decode(data)
        return None
    except (ValueError, zlib.error, KeyError, struct.error) as e:
        return "not a valid PNG (%s)" % e


def lit_problem(data, background, min_covered, floor):
    """The model must cover at least min_covered of the image, and no covered pixel may be darker than
    the ambient floor (a NaN normal or a black speckle shows as a pixel below it)."""
    w, h, ch, rows, _ = png.decode(data)
    covered = dark = 0
    for row in rows:
        for x in range(w):
            p = row[x * ch:x * ch + 3]
            if all(abs(p[i] - background[i]) <= 2 for i in range(3)):
                continue
            covered += 1
            if max(p) + 2 < floor:
                dark += 1
    if covered < min_covered * w * h:
        return "the model covers %.2f%% of the picture (expected at least %.1f%%)" % (
            100.0 * covered / (w * h), 100.0 * min_covered)
    if dark:
        return "%d covered pixels are darker than the ambient floor %d" % (dark, floor)
    return None
