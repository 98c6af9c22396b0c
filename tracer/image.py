"""Writing images the way POV-Ray writes them, through OpenImageIO.

The tracer works in linear light (``assumed_gamma 1``).  8- and 16-bit
files get the sRGB transfer curve and are rounded to the nearest code;
EXR and other float formats keep the linear values.  Files are written to a
temporary name first and renamed, so a failed write never destroys an
existing image.
"""
from __future__ import annotations

import os
import tempfile

import numpy as np

from .openimageio import openimageio

FLOAT_FORMATS = {".exr", ".hdr"}


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """The sRGB transfer curve, applied to values clipped to [0, 1]."""
    c = np.clip(linear, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)


def srgb_decode(encoded: np.ndarray) -> np.ndarray:
    c = np.clip(encoded, 0.0, 1.0)
    return np.where(c <= 0.04045, c / 12.92, np.power((c + 0.055) / 1.055, 2.4))


def display_linear(working: np.ndarray, settings) -> np.ndarray:
    """A render in the scene's working space as linear light for the file writers.

    With ``assumed_gamma G`` the scene's values are light raised to 1/G, so
    light is value^G; without gamma correction (POV-Ray's legacy scenes) the
    values go into the file unchanged, which is what the sRGB decode makes
    the sRGB encode give back.
    """
    if not settings.gamma_correction:
        return srgb_decode(working)
    if settings.assumed_gamma == 1.0:
        return working
    return np.power(np.clip(working, 0.0, None), settings.assumed_gamma)


def gamma_encode(linear: np.ndarray, gamma="srgb") -> np.ndarray:
    if gamma == "srgb":
        return srgb_encode(linear)
    return np.power(np.clip(linear, 0.0, 1.0), 1.0 / float(gamma))


def quantize(encoded: np.ndarray, bits: int = 8) -> np.ndarray:
    """Encoded [0, 1] values to integer codes, rounding to the nearest."""
    top = (1 << bits) - 1
    codes = np.floor(np.clip(encoded, 0.0, 1.0) * top + 0.5)
    return codes.astype(np.uint8 if bits == 8 else np.uint16)


def to_uint8(linear: np.ndarray, gamma="srgb") -> np.ndarray:
    return quantize(gamma_encode(linear, gamma), 8)


# Formats without an alpha channel: an image with alpha goes into them premultiplied (over black).
NO_ALPHA_FORMATS = (".jpg", ".jpeg", ".ppm", ".pnm", ".hdr")


def write_image(path, linear_rgb: np.ndarray, *, gamma="srgb") -> None:
    """Write a linear (H, W, 3) image, or (H, W, 4) with straight alpha (+UA, ``tracer/alpha.py``);
    the format follows the extension (float formats keep the alpha premultiplied)."""
    oiio = openimageio()

    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower() or ".png"
    rgb, alpha = linear_rgb[..., :3], (linear_rgb[..., 3:] if linear_rgb.shape[-1] == 4 else None)
    if alpha is not None and ext in NO_ALPHA_FORMATS:
        rgb, alpha = rgb * alpha, None        # the colours over black
    attributes = None
    if ext in FLOAT_FORMATS:
        pixels, fmt = (rgb if alpha is None else np.concatenate([rgb * alpha, alpha], axis=-1)), oiio.FLOAT
        pixels = np.ascontiguousarray(pixels, dtype=np.float32)
    else:
        bits = 16 if ext in (".tif", ".tiff") else 8
        pixels, fmt = quantize(gamma_encode(rgb, gamma), bits), (oiio.UINT16 if bits == 16 else oiio.UINT8)
        if alpha is not None:
            pixels = np.concatenate([pixels, quantize(alpha, bits)], axis=-1)     # alpha stays linear
            attributes = {"oiio:UnassociatedAlpha": 1}
    colorspace = None if fmt == oiio.FLOAT else ("sRGB" if gamma == "srgb" else "linear")
    write_pixels(path, pixels, fmt, colorspace=colorspace, attributes=attributes)


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


# libpng's row filters, by bits per channel, instead of its default adaptive choice, which made
# writing a 640x480 render 2.5-8 times as slow: 8-bit rows unfiltered (0.005 s against 0.02-0.04 s,
# files of the project's scenes 15-25% smaller), 16-bit rows filtered by their left neighbour
# (0.1 s against 0.26 s, 5% smaller; unfiltered they came out twice as big).
PNG_FILTERS = {8: 8, 16: 16}                # PNG_FILTER_NONE, PNG_FILTER_SUB


def write_pixels(path, pixels: np.ndarray, fmt, *, colorspace=None, attributes=None,
                 file_format=None) -> None:
    """Write ready pixels (H, W, C) through OpenImageIO, atomically (temp file + rename).

    ``attributes`` are extra OpenImageIO spec attributes (``{"compression": "rle"}``);
    ``file_format`` names the OpenImageIO writer when the extension does not say it.
    PNG files get PNG_FILTERS' filter unless ``attributes`` say otherwise.
    """
    oiio = openimageio()

    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".povc-", suffix=os.path.splitext(path)[1] or ".png", dir=folder)
    os.close(fd)
    try:
        out = oiio.ImageOutput.create(file_format or tmp)
        if out is None:
            raise OSError(f"cannot write {path}: {oiio.geterror()}")
        h, w = pixels.shape[:2]
        spec = oiio.ImageSpec(w, h, pixels.shape[2], fmt)
        if colorspace:
            spec.attribute("oiio:ColorSpace", colorspace)
        if out.format_name() == "png":
            bits = 16 if fmt == oiio.UINT16 else 8
            attributes = {"png:filter": PNG_FILTERS[bits], **(attributes or {})}
        for name, value in (attributes or {}).items():
            spec.attribute(name, value)
        if not out.open(tmp, spec) or not out.write_image(pixels):
            err = out.geterror()
            out.close()
            raise OSError(f"cannot write {path}: {err}")
        out.close()
        os.chmod(tmp, 0o666 & ~_umask())      # as a plain open() would make it, not mkstemp's 0600
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _read(path, channels: int, as_float: bool, unassociated: bool = False) -> np.ndarray:
    """The first ``channels`` channels of an image file, (H, W, C): uint8 for 8-bit files unless
    ``as_float`` (then values in [0, 1]), float32 otherwise; colours premultiplied by alpha
    unless ``unassociated`` (the file's own values)."""
    oiio = openimageio()

    if unassociated:
        config = oiio.ImageSpec()
        config.attribute("oiio:UnassociatedAlpha", 1)
        inp = oiio.ImageInput.open(os.fspath(path), config)
    else:
        inp = oiio.ImageInput.open(os.fspath(path))
    if inp is None:
        raise OSError(f"cannot read image {path}: {oiio.geterror()}")
    try:
        spec = inp.spec()
        fmt = oiio.UINT8 if spec.format == oiio.UINT8 and not as_float else oiio.FLOAT
        pixels = inp.read_image(0, 0, 0, min(channels, spec.nchannels), fmt)
    finally:
        inp.close()
    if pixels is None:
        raise OSError(f"cannot read image {path}")
    return pixels[..., None] if pixels.ndim == 2 else pixels


def read_image(path) -> np.ndarray:
    """Read an image as (H, W, 3): uint8 for 8-bit files, float32 otherwise.

    Grey images are repeated to three channels; alpha is dropped.
    """
    pixels = _read(path, 3, as_float=False)
    if pixels.shape[2] < 3:
        pixels = np.repeat(pixels[..., :1], 3, axis=2)
    return np.ascontiguousarray(pixels)


def read_colour_alpha(path, *, unassociated=False) -> tuple[np.ndarray, np.ndarray | None]:
    """An image's colour (H, W, 3) and alpha (H, W) or None, as floats in [0, 1] (grey repeated);
    the colour premultiplied by alpha unless ``unassociated``."""
    values = np.asarray(_read(path, 4, as_float=True, unassociated=unassociated), dtype=np.float64)
    channels = values.shape[2]
    colour = values[..., :3] if channels >= 3 else np.repeat(values[..., :1], 3, axis=2)
    alpha = values[..., 3] if channels == 4 else (values[..., 1] if channels == 2 else None)
    return colour, alpha
