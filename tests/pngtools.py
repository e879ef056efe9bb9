"""PNG reading and writing for the tests' scripts, with nothing but the standard library."""
import struct
import zlib


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def encode(width, height, rgb):
    """An 8-bit RGB PNG of `rgb` (rows top first, 3 bytes a pixel)."""
    rows = b"".join(b"\x00" + bytes(rgb[3 * width * y: 3 * width * (y + 1)]) for y in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def decode(path):
    """(width, height, rows top first of RGB bytes) of an 8-bit RGB or RGBA PNG, any filters."""
    with open(path, "rb") as f:
        data = f.read()
    at, idat = 8, b""
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, _, color = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    channels = {2: 3, 6: 4}[color]
    raw, stride, previous, rows = zlib.decompress(idat), width * channels, None, []
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        previous = previous or bytearray(stride)
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b, c = previous[x], previous[x - channels] if x >= channels else 0
            if kind == 4:
                p = a + b - c
                predictor = a if abs(p - a) <= min(abs(p - b), abs(p - c)) else (
                    b if abs(p - b) <= abs(p - c) else c)
            else:
                predictor = [0, a, b, (a + b) // 2][kind]
            line[x] = (line[x] + predictor) & 255
        rows.append(bytes(line[i] for i in range(stride) if i % channels < 3))
        previous = line
    return width, height, rows
