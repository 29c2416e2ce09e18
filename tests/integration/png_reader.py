"""Reads a PNG with the standard library (zlib; no PIL on these machines):
its size and a count of the pixels of every RGB colour. Handles 8-bit
grey, grey+alpha, RGB and RGBA images without interlacing, which is what
gnuplot's pngcairo terminal writes."""
import collections
import struct
import zlib


def read_png(path, columns=None):
    """Returns (width, height, Counter of 'rrggbb' -> pixels), counting the
    pixels of the first columns columns only if given (e.g. to leave out a
    legend on the right)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s: not a PNG" % path)
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    width, height, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or interlace != 0 or ctype not in (0, 2, 4, 6):
        raise ValueError("%s: depth %d, colour type %d, interlace %d not handled" %
                         (path, depth, ctype, interlace))
    bpp = {0: 1, 4: 2, 2: 3, 6: 4}[ctype]
    raw = zlib.decompress(idat)
    stride = width * bpp
    counted = min(width, columns or width) * bpp
    prev = bytearray(stride)
    colours = collections.Counter()
    i = 0
    for _ in range(height):
        kind = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        # Undo the row's filter (PNG specification, section 9).
        if kind == 2:
            line = bytearray((x + y) & 255 for x, y in zip(line, prev))
        elif kind != 0:
            for x in range(stride):
                a = line[x - bpp] if x >= bpp else 0
                b = prev[x]
                c = prev[x - bpp] if x >= bpp else 0
                if kind == 1:
                    line[x] = (line[x] + a) & 255
                elif kind == 3:
                    line[x] = (line[x] + (a + b) // 2) & 255
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        if ctype in (2, 6):
            colours.update(bytes(line[k:k + 3]).hex() for k in range(0, counted, bpp))
        else:
            colours.update(("%02x" % line[k]) * 3 for k in range(0, counted, bpp))
        prev = line
    return width, height, colours
