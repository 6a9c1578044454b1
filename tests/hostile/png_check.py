"""What the hostile tests check in a PNG that lightlab-render wrote, over tests/pylib/png.py."""
import os
import struct
import zlib

import png

# The time stamp a previous output is given: a file the run (re)wrote has a later one.
OLD_MTIME = 1000000000  # 2001


def sentinel_png():
    """A valid 1x1 PNG marked as the harness's own, written where a run's output goes: a failed run must
    keep it byte for byte, a successful one must replace it (no asked-for size is 1x1)."""
    return (png.SIGNATURE + png.chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)) +
            png.chunk(b"tEXt", b"Comment\0hostile_test previous output") +
            png.chunk(b"IDAT", zlib.compress(b"\x00\x12\x34\x56")) + png.chunk(b"IEND", b""))


def write_previous(path):
    data = sentinel_png()
    with open(path, "wb") as f:
        f.write(data)
    os.utime(path, (OLD_MTIME, OLD_MTIME))
    return data


def problem(data):
    try:
        png.decode(data)
        return None
    except (ValueError, zlib.error, KeyError, struct.error) as e:
        return "not a valid PNG (%s)" % e


def written_problem(path, data, previous, size):
    """Why the file at `path` is not a PNG this run wrote at `size` (None when it is). `data` is its bytes
    (None: missing), `previous` what the harness left there before the run (None: nothing)."""
    if data is None:
        return "no output file at %s" % path
    if previous is not None and data == previous:
        return "the previous file is still there: nothing was written to %s" % path
    if os.stat(path).st_mtime <= OLD_MTIME + 1:
        return "the output is not this run's (time stamp unchanged)"
    try:
        got = png.size(data)
    except ValueError as e:
        return "not a valid PNG (%s)" % e
    if tuple(got) != tuple(size):
        return "the output is %dx%d, expected %dx%d" % (got[0], got[1], size[0], size[1])
    return None


def lit_problem(data, lit):
    """The model must cover at least lit.min_covered of the image (a pixel is covered where it is not the
    background colour), no covered pixel may be darker than the ambient floor (a NaN normal or a black
    speckle shows as a pixel below it), none as bright as lit.ceiling, and lit.colour must show."""
    w, h, ch, rows, _ = png.decode(data)
    bg = lit.background
    covered = dark = bright = near = 0
    for row in rows:
        for x in range(w):
            p = row[x * ch:x * ch + 3]
            if all(abs(p[i] - bg[i]) <= 2 for i in range(3)):
                continue
            covered += 1
            if max(p) + 2 < lit.floor:
                dark += 1
            if lit.ceiling is not None and min(p) >= lit.ceiling:
                bright += 1
            if lit.colour is not None and all(abs(p[i] - lit.colour[i]) <= lit.tolerance for i in range(3)):
                near += 1
    if covered < lit.min_covered * w * h:
        return "the model covers %.2f%% of the picture (expected at least %.1f%%)" % (
            100.0 * covered / (w * h), 100.0 * lit.min_covered)
    if dark:
        return "%d covered pixels are darker than the ambient floor %d" % (dark, lit.floor)
    if bright:
        return "%d covered pixels are at least %d in every channel (a white texture?)" % (bright, lit.ceiling)
    if lit.colour is not None and near < 0.9 * covered:
        return "only %d of %d covered pixels show the colour %s (within %d)" % (
            near, covered, tuple(lit.colour), lit.tolerance)
    return None


def _near_table(value, tolerance):
    """bytes.translate table: 0 for values within `tolerance` of `value`, 1 for the others."""
    return bytes(0 if abs(v - value) <= tolerance else 1 for v in range(256))


def coverage_by_row(data, background, tolerance=3):
    """(width, height, covered) of a PNG of any size, streamed: covered[y] is how many pixels of row y are
    not the background RGBA (alpha 255 where the PNG has none), within `tolerance` per channel."""
    w, h, ch, rows = png.stream_rows(data)
    tables = [_near_table(background[c], tolerance) for c in range(ch)]
    covered = []
    for row in rows:
        mask = 0
        for c in range(ch):
            mask |= int.from_bytes(row[c::ch].translate(tables[c]), "little")
        covered.append(w - mask.to_bytes(w, "little").count(0))
    return w, h, covered
