"""Reading image files, and writing the already-encoded 8-bit images compare makes.

Encoding linear renders is the tracer's job (``tracer.image.write_image``);
this module only moves finished pixels between files and arrays.
"""
from __future__ import annotations

import os
import tempfile

import numpy as np


def read_image(path) -> np.ndarray:
    """Read an image as (H, W, 3): uint8 for 8-bit files, float32 otherwise.

    Grey images are repeated to three channels; alpha is dropped.
    """
    import OpenImageIO as oiio

    inp = oiio.ImageInput.open(os.fspath(path))
    if inp is None:
        raise OSError(f"cannot read image {path}: {oiio.geterror()}")
    try:
        spec = inp.spec()
        fmt = oiio.UINT8 if spec.format == oiio.UINT8 else oiio.FLOAT
        pixels = inp.read_image(0, 0, 0, min(3, spec.nchannels), fmt)
    finally:
        inp.close()
    if pixels is None:
        raise OSError(f"cannot read image {path}")
    if pixels.ndim == 2:
        pixels = pixels[..., None]
    if pixels.shape[2] < 3:
        pixels = np.repeat(pixels[..., :1], 3, axis=2)
    return np.ascontiguousarray(pixels)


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
