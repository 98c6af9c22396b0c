"""Reading image files, and writing the already-encoded 8-bit images compare makes.

Encoding linear renders is the tracer's job (``tracer.image.write_image``);
this module only moves finished pixels between files and arrays.
"""
from __future__ import annotations

import numpy as np

# Reading and atomic writing are the tracer's (it reads height-field images too);
# read_image is re-exported for compare's callers.
from tracer.image import read_image, write_pixels  # noqa: F401
from tracer.openimageio import openimageio


def write_uint8(path, pixels: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 image as is, atomically (temp file + rename)."""
    oiio = openimageio()

    write_pixels(path, np.ascontiguousarray(pixels, dtype=np.uint8), oiio.UINT8)


def amplified_difference(a: np.ndarray, b: np.ndarray, *, gain: int = 16) -> np.ndarray:
    """``|a - b| * gain`` clipped to 0..255, as uint8, to make small errors visible."""
    diff = np.abs(a.astype(np.int32) - b.astype(np.int32)) * gain
    return np.clip(diff, 0, 255).astype(np.uint8)
