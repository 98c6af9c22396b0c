"""How far apart two 8-bit renders are, and whether that is acceptable.

Verdict codes follow OpenImageIO's ``idiff``: 0 pass, 1 warning, 2 failure.
"""
from __future__ import annotations

import math

import numpy as np

PASS, WARNING, FAILURE = 0, 1, 2
_NAMES = {PASS: "PASS", WARNING: "WARNING", FAILURE: "FAILURE"}


def _check_pair(a: np.ndarray, b: np.ndarray) -> None:
    for name, img in (("a", a), ("b", b)):
        if img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] != 3:
            raise ValueError(f"image {name} must be uint8 (H, W, 3), "
                             f"got {img.dtype} {img.shape}")
    if a.shape != b.shape:
        raise ValueError(f"image sizes differ: {a.shape[1]}x{a.shape[0]} "
                         f"vs {b.shape[1]}x{b.shape[0]}")


def difference_metrics(a: np.ndarray, b: np.ndarray) -> dict:
    """Pixel-difference statistics of two 8-bit RGB images.

    Parameters
    ----------
    a, b : ndarray of uint8, shape (H, W, 3)
        The images; ``a`` is conventionally the reference.

    Returns
    -------
    dict
        ``max_abs``, ``mean_abs``, ``rmse``
            Channel differences in 8-bit code values (units of 1/255).
        ``psnr``
            Peak signal-to-noise ratio in dB, peak 255; ``inf`` when equal.
        ``pct_over_1_255``, ``pct_over_2_255``
            Percent of pixels whose largest channel difference exceeds 1 (2).
        ``pct_within_2_255``
            Percent of pixels whose largest channel difference is at most 2.
        ``pixels``
            The number of pixels compared.

    Raises
    ------
    ValueError
        If the images are not uint8 (H, W, 3) or differ in size.
    """
    _check_pair(a, b)
    diff = np.abs(a.astype(np.int16) - b.astype(np.int16))
    per_pixel = diff.max(axis=2)
    n = per_pixel.size
    mse = float(np.mean(diff.astype(np.float64) ** 2)) if n else 0.0
    over1 = float(np.count_nonzero(per_pixel > 1)) * 100.0 / n if n else 0.0
    over2 = float(np.count_nonzero(per_pixel > 2)) * 100.0 / n if n else 0.0
    return {
        "max_abs": int(diff.max()) if n else 0,
        "mean_abs": float(diff.mean()) if n else 0.0,
        "rmse": math.sqrt(mse),
        "psnr": math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse),
        "pct_over_1_255": over1,
        "pct_over_2_255": over2,
        "pct_within_2_255": 100.0 - over2,
        "pixels": int(n),
    }


class MetricError(ValueError):
    """A perceptual metric that could not be computed on these images."""


def flip(a: np.ndarray, b: np.ndarray) -> tuple[float, np.ndarray]:
    """NVIDIA FLIP of two 8-bit sRGB images, ``a`` the reference.

    Returns the mean error (0 equal .. 1) and the error map coloured with
    the magma colour map, as uint8 (H, W, 3).  ``flip_evaluator`` is
    imported on first use; it may abort (``SystemExit``) on input it
    dislikes, which is turned into :class:`MetricError`.
    """
    _check_pair(a, b)
    import flip_evaluator   # deferred: its extension (5-20 ms) stays off povc render (test_startup)

    ref = a.astype(np.float32) / 255.0
    test = b.astype(np.float32) / 255.0
    try:
        error_map, mean, _ = flip_evaluator.evaluate(ref, test, "LDR", inputsRGB=True,
                                                     applyMagma=True)
    except (SystemExit, RuntimeError, ValueError) as e:
        raise MetricError(f"FLIP failed: {e}") from None
    pixels = np.clip(np.rint(np.asarray(error_map, dtype=np.float64) * 255.0), 0, 255)
    return float(mean), pixels.astype(np.uint8)


def flip_error(a: np.ndarray, b: np.ndarray) -> float:
    """Mean NVIDIA FLIP error (0 equal .. 1) of two 8-bit sRGB images, ``a`` the reference."""
    return flip(a, b)[0]


SSIM_BLOCK = 8


def ssim(a: np.ndarray, b: np.ndarray) -> dict:
    """Structural similarity of two 8-bit RGB images (scikit-image, 7x7 windows).

    Returns ``ssim_mean`` (over all pixels and channels) and
    ``ssim_min_8x8``: the SSIM map averaged over channels and over each
    whole 8x8 block of pixels, and the smallest of those block means -- a
    local defect shows there even when the mean is high.  Images under
    7 pixels on a side get None for both.
    """
    _check_pair(a, b)
    h, w = a.shape[:2]
    if min(h, w) < 7:
        return {"ssim_mean": None, "ssim_min_8x8": None}
    from skimage.metrics import structural_similarity   # deferred: scikit-image costs ~0.3 s

    mean, full = structural_similarity(a, b, channel_axis=2, data_range=255, full=True)
    per_pixel = full.mean(axis=2)
    bh, bw = max(1, h // SSIM_BLOCK), max(1, w // SSIM_BLOCK)
    by, bx = min(SSIM_BLOCK, h), min(SSIM_BLOCK, w)
    blocks = per_pixel[:bh * by, :bw * bx].reshape(bh, by, bw, bx).mean(axis=(1, 3))
    return {"ssim_mean": float(mean), "ssim_min_8x8": float(blocks.min())}


def perceptual_metrics(a: np.ndarray, b: np.ndarray) -> tuple[dict, np.ndarray | None]:
    """FLIP and SSIM together: (``flip_mean``, ``ssim_mean``, ``ssim_min_8x8``; FLIP map).

    A metric that cannot be computed is None (and the map is None when FLIP is).
    """
    out = ssim(a, b)
    try:
        out["flip_mean"], flip_map = flip(a, b)
    except MetricError:
        out["flip_mean"], flip_map = None, None
    return out, flip_map


def verdict(metrics: dict, *, fail_pct_within: float = 99.5, warn_pct_within: float = 99.9,
            fail_max_abs: float | None = None) -> tuple[int, str]:
    """Judge :func:`difference_metrics` output.

    Parameters
    ----------
    metrics : dict
        As returned by :func:`difference_metrics`.
    fail_pct_within : float
        Fail when fewer than this percent of pixels are within 2/255.
    warn_pct_within : float
        Warn when fewer than this percent (but at least ``fail_pct_within``) are.
    fail_max_abs : float, optional
        Also fail when any channel differs by more than this (in 1/255).

    Returns
    -------
    (int, str)
        0 pass, 1 warning, 2 failure; and a one-line explanation.
    """
    if warn_pct_within < fail_pct_within:
        raise ValueError("warn_pct_within must be at least fail_pct_within")
    within = metrics["pct_within_2_255"]
    code = PASS
    if within < fail_pct_within:
        code = FAILURE
    elif within < warn_pct_within:
        code = WARNING
    why = ""
    if fail_max_abs is not None and metrics["max_abs"] > fail_max_abs:
        code, why = FAILURE, f" > {fail_max_abs:g}"
    threshold = {PASS: warn_pct_within, WARNING: warn_pct_within,
                 FAILURE: fail_pct_within}[code]
    relation = ">=" if within >= threshold else "<"
    psnr = metrics["psnr"]
    psnr_text = "inf" if math.isinf(psnr) else f"{psnr:.1f}"
    text = (f"{_NAMES[code]}: {within:.3f}% of pixels within 2/255 ({relation} {threshold:g}%), "
            f"max diff {metrics['max_abs']}/255{why}, PSNR {psnr_text} dB")
    return code, text
