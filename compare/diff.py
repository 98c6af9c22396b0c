"""``povc diff A B``: compare two image files the way OpenImageIO's ``idiff`` does.

Pixel values are compared as floats in [0, 1] (8-bit files are divided by
255).  A pixel is *over* a threshold when any of its channels differs by
more than it.  The verdict, as ``idiff`` gives it:

* FAILURE when more than ``failpercent`` % of the pixels are over ``fail``,
  or any channel differs by more than ``hardfail``;
* otherwise WARNING when more than ``warnpercent`` % are over ``warn``, or
  any channel differs by more than ``hardwarn``;
* otherwise PASS.

Exit codes: 0 pass, 1 warning, 2 failure, 3 the images differ in size or
channel count, 4 a file could not be read (or written).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tracer.openimageio import openimageio

from .images import write_uint8

PASS, WARNING, FAILURE, SIZE_MISMATCH, FILE_ERROR = 0, 1, 2, 3, 4
VERDICTS = {PASS: "PASS", WARNING: "WARNING", FAILURE: "FAILURE"}
_CHANNELS = "RGBA"


@dataclass(frozen=True)
class Thresholds:
    """idiff's thresholds, in [0, 1] units and percent; the defaults are idiff's."""

    fail: float = 1e-6
    failpercent: float = 0.0
    hardfail: float = math.inf
    warn: float = 1e-6
    warnpercent: float = 0.0
    hardwarn: float = math.inf


@dataclass(frozen=True)
class DiffResult:
    """The statistics idiff prints, and the verdict."""

    code: int
    mean_error: float
    rms_error: float
    psnr: float
    max_error: float
    max_at: tuple[int, int, int]  # x, y, channel
    nwarn: int
    nfail: int
    pixels: int


class ImageFileError(OSError):
    """An image that cannot be read or written."""


def load(path) -> np.ndarray:
    """An image file as float32 (H, W, C) in its own channels, 8-bit scaled to [0, 1]."""
    oiio = openimageio()

    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ImageFileError(f"cannot open {path}: no such file")
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise ImageFileError(f"cannot read {path}: {oiio.geterror()}")
    try:
        spec = inp.spec()
        pixels = inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
    finally:
        inp.close()
    if pixels is None:
        raise ImageFileError(f"cannot read {path}")
    if pixels.ndim == 2:
        pixels = pixels[..., None]
    return np.ascontiguousarray(pixels, dtype=np.float32)


def compare_arrays(a: np.ndarray, b: np.ndarray, t: Thresholds = Thresholds()) -> DiffResult:
    """Compare two float (H, W, C) images of the same shape (``a`` the reference)."""
    if a.shape != b.shape:
        raise ValueError(f"shapes differ: {a.shape} vs {b.shape}")
    diff = np.abs(a.astype(np.float64) - b.astype(np.float64))
    n = diff.shape[0] * diff.shape[1]
    if diff.size == 0:
        return DiffResult(PASS, 0.0, 0.0, math.inf, 0.0, (0, 0, 0), 0, 0, 0)
    per_pixel = diff.max(axis=2)
    nwarn = int(np.count_nonzero(per_pixel > t.warn))
    nfail = int(np.count_nonzero(per_pixel > t.fail))
    y, x, c = np.unravel_index(int(np.argmax(diff)), diff.shape)
    max_error = float(diff[y, x, c])
    rms = math.sqrt(float(np.mean(diff * diff)))
    if nfail > t.failpercent / 100.0 * n or max_error > t.hardfail:
        code = FAILURE
    elif nwarn > t.warnpercent / 100.0 * n or max_error > t.hardwarn:
        code = WARNING
    else:
        code = PASS
    psnr = math.inf if rms == 0 else 20.0 * math.log10(1.0 / rms)
    return DiffResult(code, float(diff.mean()), rms, psnr, max_error, (int(x), int(y), int(c)),
                      nwarn, nfail, n)


def report_lines(name_a, name_b, r: DiffResult, t: Thresholds) -> list[str]:
    """The human-readable report: the statistics, then the verdict word."""
    x, y, c = r.max_at
    channel = _CHANNELS[c] if c < len(_CHANNELS) else str(c)
    pct = (lambda k: 100.0 * k / r.pixels if r.pixels else 0.0)
    psnr = "inf" if math.isinf(r.psnr) else f"{r.psnr:.4g}"
    lines = [f'Comparing "{name_a}" and "{name_b}"',
             f"  Mean error = {r.mean_error:.6g}",
             f"  RMS error = {r.rms_error:.6g}",
             f"  Peak SNR = {psnr}",
             f"  Max error  = {r.max_error:.6g} @ ({x}, {y}, {channel})",
             f"  {r.nwarn} pixels ({pct(r.nwarn):.3g}%) over {t.warn:g} (warn)",
             f"  {r.nfail} pixels ({pct(r.nfail):.3g}%) over {t.fail:g} (fail)",
             VERDICTS[r.code]]
    return lines


def write_difference_images(folder, a: np.ndarray, b: np.ndarray) -> list[Path]:
    """``diff.png`` (|a - b|) and ``diff_x16.png`` (amplified 16x), first three channels."""
    folder = Path(folder)
    diff = np.abs(a.astype(np.float64) - b.astype(np.float64))[..., :3]
    if diff.shape[2] < 3:
        diff = np.repeat(diff[..., :1], 3, axis=2)
    written = []
    for name, gain in (("diff.png", 1.0), ("diff_x16.png", 16.0)):
        pixels = np.clip(np.rint(diff * gain * 255.0), 0, 255).astype(np.uint8)
        write_uint8(folder / name, pixels)
        written.append(folder / name)
    return written


def diff_files(path_a, path_b, t: Thresholds = Thresholds(), *, out=None,
               echo=print) -> int:
    """Compare two image files, print the report through ``echo``, return the exit code."""
    try:
        a, b = load(path_a), load(path_b)
    except ImageFileError as e:
        echo(f"povc diff: {e}")
        return FILE_ERROR
    if a.shape != b.shape:
        echo(f'Comparing "{path_a}" and "{path_b}"')
        echo(f"  Images differ in size or channels: {a.shape[1]}x{a.shape[0]}x{a.shape[2]} "
             f"vs {b.shape[1]}x{b.shape[0]}x{b.shape[2]}")
        echo("FAILURE")
        return SIZE_MISMATCH
    result = compare_arrays(a, b, t)
    lines = report_lines(path_a, path_b, result, t)
    for line in lines[:-1]:
        echo(line)
    if out is not None:
        try:
            written = write_difference_images(out, a, b)
        except OSError as e:
            echo(f"povc diff: {e}")
            return FILE_ERROR
        echo("  difference images: " + ", ".join(str(p) for p in written))
    echo(lines[-1])
    return result.code
