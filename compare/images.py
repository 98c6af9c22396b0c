"""Reading image files, and writing the already-encoded 8-bit images compare makes.

Encoding linear renders is the tracer's job (``tracer.image.write_image``);
this module only moves finished pixels between files and arrays.
"""
from __future__ import annotations

import os
import tempfile

import numpy as np


# Reading is shared with the tracer (which reads height-field images too).
from tracer.image import read_image  # noqa: E402,F401  (re-exported)


def write_uint8(path, pixels: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 image as is, atomically (temp file + rename)."""
    import OpenImageIO as oiio

    pixels = np.ascontiguousarray(pixels, dtype=np.uint8)
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".povc-", suffix=os.path.splitext(path)[1], dir=folder)
    os.close(fd)
    try:
        out = oiio.ImageOutput.create(tmp)
        if out is None:
            raise OSError(f"cannot write {path}: {oiio.geterror()}")
        h, w = pixels.shape[:2]
        ok = out.open(tmp, oiio.ImageSpec(w, h, pixels.shape[2], oiio.UINT8))
        ok = ok and out.write_image(pixels)
        err = out.geterror()
        out.close()
        if not ok:
            raise OSError(f"cannot write {path}: {err}")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def amplified_difference(a: np.ndarray, b: np.ndarray, *, gain: int = 16) -> np.ndarray:
    """``|a - b| * gain`` clipped to 0..255, as uint8, to make small errors visible."""
    diff = np.abs(a.astype(np.int32) - b.astype(np.int32)) * gain
    return np.clip(diff, 0, 255).astype(np.uint8)
