"""Dispersion as POV-Ray 3.7 traces it: where a ray is refracted by a dispersive interior it is
split into bands of the spectrum, each refracted with its own index and traced on alone; what
each band sees is tinted by the band's hue and the bands are averaged.  A ray already split (a
"monochromatic" ray, and every ray it spawns) is not split again: later dispersive surfaces
refract it with its own band's index.

The band a batch of rays carries is held here for the ray tree traced under ``monochromatic``
(one band per batch: the split traces each band's rays as one batch), per thread.  The hues
are POV-Ray's table of sRGB colour integrated over wavelength (spectral.cpp's third variant).
"""
from __future__ import annotations

import contextlib
import contextvars

import numpy as np

VIOLET_NM = 380.0                       # the spectrum's ends
RED_NM = 730.0
BANDWIDTH_NM = RED_NM - VIOLET_NM
CENTER_NM = (VIOLET_NM + RED_NM) / 2    # the wavelength refracted with the nominal ior
# bands a dispersive interior splits rays into unless dispersion_samples says otherwise
DEFAULT_SAMPLES = 7
# no dispersion where the ratio of dispersions is within this of 1 (POV-Ray's EPSILON)
NONE_EPSILON = 1e-10

HUE_TABLE_BASE_NM = 375.0
HUE_TABLE_STEP_NM = 5.0
# the sRGB colour (r, g, b) integrated from the violet end to each wavelength, every 5 nm from 375 nm
HUE_INTEGRAL = np.array([
    (0.0000,0.0000,0.0000), (0.0009,0.0000,0.0038), (0.0029,0.0000,0.0113),
    (0.0058,0.0000,0.0222), (0.0094,0.0000,0.0363), (0.0135,0.0000,0.0534),
    (0.0178,0.0000,0.0734), (0.0223,0.0000,0.0960), (0.0267,0.0000,0.1210),
    (0.0308,0.0000,0.1482), (0.0344,0.0000,0.1775), (0.0374,0.0000,0.2085),
    (0.0394,0.0000,0.2412), (0.0404,0.0000,0.2753), (0.0404,0.0000,0.3106),
    (0.0404,0.0000,0.3470), (0.0404,0.0000,0.3841), (0.0404,0.0000,0.4219),
    (0.0404,0.0000,0.4600), (0.0404,0.0000,0.4984), (0.0404,0.0000,0.5368),
    (0.0404,0.0000,0.5750), (0.0404,0.0000,0.6128), (0.0404,0.0000,0.6500),
    (0.0404,0.0000,0.6864), (0.0404,0.0045,0.7218), (0.0404,0.0131,0.7560),
    (0.0404,0.0256,0.7888), (0.0404,0.0417,0.8200), (0.0404,0.0612,0.8494),
    (0.0404,0.0839,0.8768), (0.0404,0.1095,0.9020), (0.0404,0.1378,0.9248),
    (0.0404,0.1684,0.9449), (0.0404,0.2013,0.9623), (0.0404,0.2360,0.9767),
    (0.0404,0.2724,0.9878), (0.0404,0.3102,0.9956), (0.0404,0.3492,0.9997),
    (0.0404,0.3891,1.0000), (0.0429,0.4297,1.0000), (0.0502,0.4707,1.0000),
    (0.0620,0.5119,1.0000), (0.0780,0.5530,1.0000), (0.0979,0.5937,1.0000),
    (0.1215,0.6340,1.0000), (0.1483,0.6733,1.0000), (0.1781,0.7117,1.0000),
    (0.2105,0.7487,1.0000), (0.2454,0.7841,1.0000), (0.2823,0.8178,1.0000),
    (0.3210,0.8494,1.0000), (0.3611,0.8786,1.0000), (0.4024,0.9054,1.0000),
    (0.4446,0.9293,1.0000), (0.4873,0.9501,1.0000), (0.5302,0.9677,1.0000),
    (0.5731,0.9817,1.0000), (0.6155,0.9919,1.0000), (0.6573,0.9981,1.0000),
    (0.6982,1.0000,1.0000), (0.7377,1.0000,1.0000), (0.7756,1.0000,1.0000),
    (0.8116,1.0000,1.0000), (0.8454,1.0000,1.0000), (0.8767,1.0000,1.0000),
    (0.9052,1.0000,1.0000), (0.9306,1.0000,1.0000), (0.9525,1.0000,1.0000),
    (0.9707,1.0000,1.0000), (0.9849,1.0000,1.0000), (0.9947,1.0000,1.0000),
    (0.9998,1.0000,1.0000), (1.0000,1.0000,1.0000),])

# the band (index, count) the rays now being traced carry; None: white rays, not yet split
_band = contextvars.ContextVar("dispersion band", default=None)


def current_band():
    """(band, bands) of the rays being traced, or None for rays not split into bands."""
    return _band.get()


@contextlib.contextmanager
def monochromatic(band: int, bands: int):
    """Trace the rays of one band of ``bands`` (and all they spawn) within this block."""
    token = _band.set((band, bands))
    try:
        yield
    finally:
        _band.reset(token)


def band_extent(band: int, bands: int):
    """(peak wavelength, bandwidth) in nm of band ``band`` of ``bands``, in single precision as
    POV-Ray keeps them."""
    wavelength = np.float32(VIOLET_NM + BANDWIDTH_NM * ((band + 0.5) / bands))
    return wavelength, np.float32(BANDWIDTH_NM / bands)


def hue_integral(wavelength) -> np.ndarray:
    """The table's integrated colour at ``wavelength`` nm, linearly interpolated, clamped to its ends."""
    size = len(HUE_INTEGRAL)
    offset = min(max((float(wavelength) - HUE_TABLE_BASE_NM) / HUE_TABLE_STEP_NM, 0.0), size - 1.0)
    index = min(int(offset), size - 2)
    offset -= index
    return (1.0 - offset) * HUE_INTEGRAL[index] + offset * HUE_INTEGRAL[index + 1]


def band_hue(band: int, bands: int) -> np.ndarray:
    """The colour (3,) a band's light is tinted by: the table's integral over the band, per unit of
    the spectrum's width (so that the bands' hues average to nearly white)."""
    wavelength, width = band_extent(band, bands)
    half = np.float32(width / np.float32(2))
    upper, lower = np.float32(wavelength + half), np.float32(wavelength - half)
    return (hue_integral(upper) - hue_integral(lower)) * (BANDWIDTH_NM / float(width))


def band_ratio(ratio, dispersion, band: int, bands: int):
    """The ratio of indices a band is refracted with, from the nominal ``ratio`` and the ratio of
    the two sides' dispersions: violet bends most, the spectrum's centre keeps the nominal ratio."""
    wavelength, _ = band_extent(band, bands)
    return ratio * np.power(dispersion, -(float(wavelength) - CENTER_NM) / BANDWIDTH_NM)


def interior_dispersions(interiors):
    """(dispersion ratios, sample counts) per interior with the air's (1, the default count) last,
    so that index -1 is the air; None where no interior is dispersive."""
    ratios = np.array([i.dispersion_ratio for i in interiors] + [1.0])
    if np.all(np.abs(ratios - 1.0) < NONE_EPSILON):
        return None
    samples = np.array([i.dispersion_samples for i in interiors] + [DEFAULT_SAMPLES], np.int64)
    return ratios, samples


def crossing_dispersion(dispersions, tex_interior, medium):
    """(dispersion ratio before / after, bands) of rays in interior ``medium`` (-1 the air) crossing
    surfaces of interiors ``tex_interior``, one medium at a time: into the surface's interior, or
    out of it into the air where the ray is in it."""
    ratios, samples = dispersions
    leaving = (medium >= 0) & (medium == tex_interior)
    ratio = np.where(leaving, ratios[tex_interior], ratios[medium] / ratios[tex_interior])
    return ratio, samples[tex_interior]


def surface_dispersion(ps, tex, medium, inside):
    """(the ratio of dispersions before / after, the bands a split takes) where rays of a prepared
    scene ``ps`` pass surfaces of textures ``tex``: by their lists of interiors ``inside`` where kept
    (``InteriorLists.dispersion_crossing``), else by their one ``medium``; None where no interior
    disperses."""
    dispersions = interior_dispersions(ps.table.interiors)
    if dispersions is None:
        return None
    if inside is not None:
        return ps.interior_lists.dispersion_crossing(inside, tex, dispersions)
    return crossing_dispersion(dispersions, ps.table.interior[tex], medium)


def split_rows(dispersion_ratio) -> np.ndarray:
    """The rows of rays to split into bands: dispersive crossings of rays not split yet."""
    if current_band() is not None:
        return np.zeros(len(dispersion_ratio), dtype=bool)
    return np.abs(dispersion_ratio - 1.0) >= NONE_EPSILON


def banded_ratio(ratio, dispersion_ratio):
    """The ratio of indices rays of the current band cross with (``ratio`` itself for white rays and
    crossings that do not disperse), and whether each crossing refracts the band at all."""
    band = current_band()
    dispersive = np.abs(dispersion_ratio - 1.0) >= NONE_EPSILON
    if band is None:
        return ratio, np.zeros(len(ratio), dtype=bool)
    return np.where(dispersive, band_ratio(ratio, dispersion_ratio, *band), ratio), dispersive
