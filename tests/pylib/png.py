"""The Python tests' one PNG reader (zlib alone, no third-party module): the chunk walk with every CRC
checked, the header, 8-bit non-interlaced grey, grey+alpha, RGB and RGBA pixels unfiltered row by row,
and the tEXt chunks (the settings LightLab writes into its pictures); a streaming row reader for pictures
too large to hold. Also the chunk writer the tests' own PNGs are built with."""
import collections
import functools
import struct
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}  # colour type -> channels

Image = collections.namedtuple("Image", "width height channels rows text")


def chunk(kind, body):
    """One chunk as written: length, type, body and CRC."""
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def chunks(data):
    """Yields (type, body, end) for each chunk up to IEND, `end` the offset just past it, each CRC checked.
    Raises ValueError on a missing signature, a truncated chunk, a bad CRC or a missing IEND."""
    if data is None or data[:8] != SIGNATURE:
        raise ValueError("not a PNG")
    pos = 8
    while pos + 12 <= len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        end = pos + 12 + n
        if end > len(data):
            raise ValueError("truncated chunk")
        body = data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack(">I", data[pos + 8 + n:end])
        if zlib.crc32(kind + body) != crc:
            raise ValueError("bad CRC in %s" % kind)
        yield kind, body, end
        if kind == b"IEND":
            return
        pos = end
    raise ValueError("no IEND")


def structure_problem(data):
    """Cheap check for polling: the signature, every chunk's CRC and a final IEND, without inflating.
    None when whole, else what is wrong."""
    try:
        end = 0
        for _, _, end in chunks(data):
            pass
    except ValueError as e:
        return str(e)
    return None if end == len(data) else "bytes after IEND"


def size(source):
    """(width, height) from the header of a PNG: its bytes, or a file of which nothing else is read."""
    if isinstance(source, (bytes, bytearray)):
        head = source[:24]
    else:
        with open(source, "rb") as f:
            head = f.read(24)
    if head[:8] != SIGNATURE or head[12:16] != b"IHDR":
        raise ValueError("%s: not a PNG" % ("data" if isinstance(source, (bytes, bytearray)) else source))
    return struct.unpack(">II", head[16:24])


def inflated(data):
    """The image data inflated piece by piece, for a picture too large to unfilter here."""
    inflate = zlib.decompressobj()
    for kind, body, _ in chunks(data):
        if kind == b"IDAT":
            yield inflate.decompress(body)


@functools.lru_cache(maxsize=4)
def _byte_masks(n):
    return int.from_bytes(b"\x7f" * n, "little"), int.from_bytes(b"\x80" * n, "little")


def _add_bytes(a, b):
    """Byte-wise (a + b) mod 256 of two equal-length byte strings, in a few big-integer operations (no
    carry crosses a byte: the low seven bits are added apart and the top bit is the exclusive or)."""
    n = len(a)
    low, high = _byte_masks(n)
    x, y = int.from_bytes(a, "little"), int.from_bytes(b, "little")
    return (((x & low) + (y & low)) ^ ((x ^ y) & high)).to_bytes(n, "little")


def _unfilter_line(f, line, prev, ch):
    """One row unfiltered: filter types NONE and UP at C speed, SUB, AVERAGE and PAETH byte by byte."""
    if f == 0:
        return bytes(line)
    if f == 2:
        return _add_bytes(line, prev)
    line = bytearray(line)
    for x in range(len(line)):
        a = line[x - ch] if x >= ch else 0
        b = prev[x]
        c = prev[x - ch] if x >= ch else 0
        if f == 1:
            line[x] = (line[x] + a) & 255
        elif f == 3:
            line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        else:
            raise ValueError("unknown filter type %d" % f)
    return bytes(line)


def stream_rows(data):
    """(width, height, channels, rows) of an 8-bit non-interlaced PNG, `rows` a generator of its
    unfiltered rows top-down, inflated and unfiltered one at a time: a 16384x16384 picture is read in
    seconds and one row of memory. The generator raises ValueError on pixel data of the wrong size."""
    ihdr = None
    for kind, body, _ in chunks(data):
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
            break
    if not ihdr:
        raise ValueError("no IHDR")
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or interlace or ctype not in CHANNELS:
        raise ValueError("unexpected layout")
    ch = CHANNELS[ctype]
    stride = w * ch

    def pieces():
        # Bounded inflation: 256 KiB of a blank picture's data can inflate to hundreds of megabytes.
        inflate = zlib.decompressobj()
        for kind, body, _ in chunks(data):
            if kind != b"IDAT":
                continue
            yield inflate.decompress(body, 1 << 22)
            while inflate.unconsumed_tail:
                yield inflate.decompress(inflate.unconsumed_tail, 1 << 22)
        yield inflate.flush()

    def rows():
        prev, pending, y = bytes(stride), b"", 0
        for piece in pieces():
            pending += piece
            at = 0
            while len(pending) - at >= stride + 1:
                if y == h:
                    raise ValueError("pixel data of the wrong size")
                prev = _unfilter_line(pending[at], pending[at + 1:at + 1 + stride], prev, ch)
                at += stride + 1
                y += 1
                yield prev
            pending = pending[at:]
        if y != h or pending:
            raise ValueError("pixel data of the wrong size")
    return w, h, ch, rows()


def _unfilter(raw, width, height, ch):
    stride = width * ch
    if len(raw) != height * (stride + 1):
        raise ValueError("pixel data of the wrong size")
    rows, prev = [], bytearray(stride)
    for y in range(height):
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
    return rows


def decode(data):
    """Image(width, height, channels, rows, text) of an 8-bit non-interlaced PNG, `rows` the unfiltered
    bytes of each row and `text` its tEXt chunks as {keyword: text}; raises ValueError (or zlib.error on
    broken image data) otherwise."""
    idat, ihdr, text = [], None, {}
    for kind, body, _ in chunks(data):
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"tEXt":
            key, _, value = body.partition(b"\0")
            text[key.decode("latin-1")] = value.decode("latin-1")
    if not ihdr:
        raise ValueError("no IHDR")
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or interlace or ctype not in CHANNELS:
        raise ValueError("unexpected layout")
    ch = CHANNELS[ctype]
    return Image(w, h, ch, _unfilter(zlib.decompress(b"".join(idat)), w, h, ch), text)


def read(path):
    """decode() of the file at `path`, the path named in any error."""
    with open(path, "rb") as f:
        data = f.read()
    try:
        return decode(data)
    except (ValueError, zlib.error, struct.error) as e:
        raise ValueError("%s: %s" % (path, e)) from e
