#!/usr/bin/python3
"""check_png.py FILE... : each is a valid, non-trivial PNG.

Checks the 8-byte PNG signature and the IHDR chunk (its CRC recomputed with zlib), a size of
more than 5 KB, and, decoding with matplotlib's PNG reader, that at least 1% of the pixels differ from the
corner (background) colour: not a blank image.
"""
import struct
import sys
import zlib

MIN_BYTES = 5000
SIGNATURE = b"\x89PNG\r\n\x1a\n"


def check(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != SIGNATURE:
        return f"{path}: not a PNG (signature {data[:8]!r})"
    if len(data) <= MIN_BYTES:
        return f"{path}: only {len(data)} bytes (expected > {MIN_BYTES})"
    length, kind = struct.unpack(">I4s", data[8:16])
    if kind != b"IHDR" or length != 13:
        return f"{path}: first chunk is {kind!r} of length {length}, expected IHDR of 13"
    body = data[16:16 + length]
    (crc,) = struct.unpack(">I", data[16 + length:20 + length])
    if zlib.crc32(kind + body) != crc:
        return f"{path}: IHDR CRC mismatch"
    width, height = struct.unpack(">II", body[:8])
    if width < 200 or height < 200:
        return f"{path}: {width}x{height} pixels, expected at least 200x200"
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import numpy as np
    pixels = mpimg.imread(path)
    if pixels.shape[:2] != (height, width):
        return f"{path}: decoded {pixels.shape[:2]}, IHDR says {(height, width)}"
    flat = pixels.reshape(-1, pixels.shape[-1])
    drawn = np.count_nonzero(np.any(flat != flat[0], axis=1)) / len(flat)
    if drawn < 0.01:   # a figure with axes, lines and text covers far more than 1%
        return f"{path}: {100 * drawn:.2f}% of pixels differ from the background: blank"
    return None


def main():
    errors = [e for e in (check(p) for p in sys.argv[1:]) if e]
    for e in errors:
        print(e, file=sys.stderr)
    return 1 if errors or len(sys.argv) < 2 else 0


if __name__ == "__main__":
    sys.exit(main())
