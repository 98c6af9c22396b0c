"""``#write (F, uint8 …, sint16be …)``: numbers written as raw bytes, as POV-Ray 3.7 writes them.

A binary word applies to the numbers after it up to the next comma; each number (each
component of a vector) is rounded to the nearest whole number, clamped to the format's
range, and written in the format's byte order.
"""
from __future__ import annotations

import math
import struct

# format: (smallest, largest, struct code) -- POV-Ray 3.7's eight binary #write words
FORMATS = {
    "sint8": (-128, 127, "<b"), "uint8": (0, 255, "<B"),
    "sint16le": (-32768, 32767, "<h"), "sint16be": (-32768, 32767, ">h"),
    "uint16le": (0, 65535, "<H"), "uint16be": (0, 65535, ">H"),
    "sint32le": (-2147483648, 2147483647, "<i"), "sint32be": (-2147483648, 2147483647, ">i"),
}


def encoded(fmt: str, numbers) -> bytes:
    """The bytes ``#write`` writes for ``numbers`` (floats) in binary format ``fmt``."""
    low, high, code = FORMATS[fmt]
    out = bytearray()
    for x in numbers:
        # as POV-Ray: at or beyond a bound the bound, else rounded half up; NaN writes zero bytes
        # (POV-Ray's conversion of NaN to an integer gives the lowest long, whose low bytes are 0)
        if x != x:
            n = 0
        else:
            n = low if x <= low else high if x >= high else int(math.floor(x + 0.5))
        out += struct.pack(code, n)
    return bytes(out)
