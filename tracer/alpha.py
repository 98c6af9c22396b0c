"""The alpha channel (POV-Ray's +UA, Output_Alpha): how transparent each pixel is.

POV-Ray 3.7 keeps colours with associated (premultiplied) alpha while it
traces (``backend/render/trace.cpp``): with +UA a camera ray, or one refracted
from it, that escapes sees the background as one more sky-sphere layer, its
colour times its opacity and its filter and transmit passed on as the ray's
transmittance; a ray reflected on the way sees the background opaque (its
filter and transmit ignored).  A surface passes on the transmittance of its
refracted ray, times what its layers let through and the interior's fading
(``integrator.transmitted``); a surface no light passes is opaque.  The
file writers then undo the premultiplication (PNG, TGA, BMP: ``unpremultiplied``,
which ``tracer.scheduler.render_image`` applies) or keep it (OpenEXR:
``compare/outputs.py`` multiplies again; its alpha is then the raised one of
``unpremultiplied`` where a pixel is brighter than its alpha, where POV-Ray's
EXR keeps the traced one).
"""
from __future__ import annotations

import numpy as np

from .grey import GREY
from .image import display_linear
from .pigments import sky, transmitted_filter

# POV-Ray's stand-in for an alpha of 0 when it divides by alpha (base/image/encoding.cpp).
ALPHA_EPSILON = 1.0e-6


def background_rgbft(ps) -> np.ndarray:
    """The scene's background as POV-Ray keeps it with +UA (rgbft)."""
    bg = np.zeros(5)
    given = np.asarray(ps.scene.background, dtype=np.float64).ravel()
    bg[:given.size] = given[:5]
    return bg


def escaped(ps, d, escaped_rows, reflected) -> tuple[np.ndarray, np.ndarray]:
    """(colour (N, 3), transmittance (N,)) that rays with unit directions ``d`` see where they
    escape, with +UA; ``reflected``: the rays were mirrored on the way (the background opaque)."""
    bg = background_rgbft(ps)
    n = len(d)
    if reflected:
        return sky(ps, d, escaped_rows, background=bg[:3]), np.zeros(n)
    if ps.settings.language_version < 3.7:
        return np.zeros((n, 3)), np.ones(n)          # a 3.6 scene's sky is all transparent
    opacity = 1.0 - bg[3] - bg[4]
    passed = np.empty((n, 3))
    color = sky(ps, d, escaped_rows, passed_out=passed, background=bg[:3] * opacity)
    behind = transmitted_filter(bg[None, :])[0]
    transmit = np.minimum(1.0, np.abs((passed * behind) @ GREY))
    return color, transmit


def compiled_exact(ps) -> bool:
    """Whether the compiled path's alpha is POV-Ray's: it gives hits none and escaping rays the
    background's transmit, without sky sphere, light passing through surfaces, or a background
    whose filter counts or which reflections would see otherwise."""
    if not ps.settings.output_alpha:
        return True
    bg = background_rgbft(ps)
    sphere = ps.scene.sky_sphere
    return (not ps.any_transparency and (sphere is None or not sphere.pigments) and bg[3] == 0
            and (bg[4] == 0 or not ps.any_reflection))


def display_rgba(traced: np.ndarray, settings) -> np.ndarray:
    """A render's traced pixels (..., 4: premultiplied colour, transmittance; the scene's working
    space) as the writers take them with +UA: straight linear colours and alpha."""
    rgba = np.concatenate([traced[..., :3], np.clip(1.0 - traced[..., 3:], 0.0, 1.0)], axis=-1)
    rgba = unpremultiplied(rgba)
    rgba[..., :3] = display_linear(rgba[..., :3], settings)
    return rgba


def unpremultiplied(rgba: np.ndarray) -> np.ndarray:
    """Colours (..., 4: premultiplied rgb, alpha) made straight, as POV-Ray's PNG, TGA and BMP
    writers store them (``base/image/encoding.cpp``): a pixel brighter (grey) than its alpha
    first has its alpha raised to that brightness (at most 1), so that its highlight survives."""
    out = rgba.copy()
    bright = rgba[..., :3] @ GREY
    out[..., 3] = np.where(bright > rgba[..., 3], np.minimum(1.0, bright), rgba[..., 3])
    alpha = np.where(out[..., 3] == 0.0, ALPHA_EPSILON, out[..., 3])
    out[..., :3] = rgba[..., :3] / alpha[..., None]
    return out
