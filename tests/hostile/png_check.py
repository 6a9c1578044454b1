"""Just enough PNG decoding to check what lightlab-render wrote (no third-party modules)."""
import struct
import zlib


def sentinel_png():
    """A valid 1x1 PNG, written where a failed run's output would go."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(b"\x00\x12\x34\x56")) + chunk(b"IEND", b""))


def decode(data):
    """(width, height, channels, rows) of an 8-bit non-interlaced PNG; raises ValueError otherwise."""
    if data is None or data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, ihdr, end = 8, b"", None, False
    while pos + 8 <= len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if len(body) != n or pos + 12 + n > len(data):
            raise ValueError("truncated chunk")
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        if zlib.crc32(kind + body) != crc:
            raise ValueError("bad CRC in %s" % kind)
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            end = True
            break
        pos += 12 + n
    if not ihdr or not end:
        raise ValueError("no IHDR or IEND")
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or interlace:
        raise ValueError("unexpected layout")
    ch = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    raw = zlib.decompress(idat)
    stride = w * ch
    if len(raw) != h * (stride + 1):
        raise ValueError("pixel data of the wrong size")
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - ch] if x >= ch else 0
            b = prev[x]
            c = prev[x - ch] if x >= ch else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, ch, rows


def structure_problem(data):
    """Cheap check for polling: signature, every chunk's CRC and a final IEND, without inflating."""
    if data is None or data[:8] != b"\x89PNG\r\n\x1a\n":
        return "not a PNG"
    pos = 8
    while pos + 12 <= len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if pos + 12 + n > len(data):
            return "truncated"
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        if zlib.crc32(data[pos + 4:pos + 8 + n]) != crc:
            return "bad CRC"
        if kind == b"IEND":
            return None if pos + 12 + n == len(data) else "bytes after IEND"
        pos += 12 + n
    return "no IEND"


def problem(data):
    try:
        decode(data)
        return None
    except (ValueError, zlib.error, KeyError, struct.error) as e:
        return "not a valid PNG (%s)" % e


def lit_problem(data, background, min_covered, floor):
    """The model must cover at least min_covered of the image, and no covered pixel may be darker than
    the ambient floor (a NaN normal or a black speckle shows as a pixel below it)."""
    w, h, ch, rows = decode(data)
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
