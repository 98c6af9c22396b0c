"""image_map: a picture wrapped onto space, as POV-Ray maps it.

The pigment's point is turned into image coordinates (u, v) in pixels by a
map type:

* 0, planar: x across the image and y up it, the unit square holding the
  picture once (repeated beyond it, or clear outside with ``once``);
* 1, spherical: longitude around y and latitude of the point's direction;
* 2, cylindrical: the angle around y, and the height y in [0, 1];
* 5, torus: the angles around and across a torus of major radius 1.

The image is sampled at the pixel holding (u, v) (the image's top row is
v = height), or blended from the four pixels around it (``interpolate 2``
bilinear, ``4`` normalised distance) or the sixteen around it (``3``, bicubic),
with POV-Ray's weights.  Pixels carry five channels: the image's colour,
its alpha as transmit, plus ``filter all`` / ``transmit all``.  Outside the
image (``once``) the pigment is clear: white with transmit 1.

Colours are kept as the file stores them.  Where POV-Ray holds them
premultiplied by alpha (OpenEXR and TIFF by default, any file with
``premultiplied on``), they are blended so and divided by the blend's
opacity, 1 - transmit (``transmit all`` included, as POV-Ray counts it).
"""
from __future__ import annotations

import numpy as np

from ..image import read_colour_alpha, srgb_decode
from ..pillow import open_picture
from .pigments import Pigment

PLANAR, SPHERICAL, CYLINDRICAL, TORUS = 0, 1, 2, 5
MAP_TYPES = (PLANAR, SPHERICAL, CYLINDRICAL, TORUS)
NONE, BILINEAR, BICUBIC, NORMALIZED_DISTANCE = 0, 2, 3, 4
INTERPOLATIONS = (NONE, BILINEAR, BICUBIC, NORMALIZED_DISTANCE)
EPSILON = 1e-10             # POV-Ray nudges every coordinate by this before wrapping (and divides by no opacity below it)
CLEAR = (1.0, 1.0, 1.0, 0.0, 1.0)


def wrap(value, limit):
    """value into [0, limit), negative values too (POV-Ray's wrap)."""
    v = np.fmod(value, limit)
    v = np.where(v < 0.0, v + limit, v)
    return np.where(v >= limit, 0.0, v)


def _longitude(x, z):
    """The angle of (x, z) from +x towards +z, as a fraction of a turn in [0, 1)."""
    length = np.sqrt(x * x + z * z)
    with np.errstate(invalid="ignore", divide="ignore"):
        theta = np.arccos(np.clip(x / length, -1.0, 1.0))
    theta = np.where(z < 0.0, 2 * np.pi - theta, theta)
    theta = np.where(z == 0.0, np.where(x > 0, 0.0, np.pi), theta)
    return np.where(length == 0.0, 0.0, theta / (2 * np.pi)), length


class ImageMap(Pigment):
    """``pixels`` (H, W, 5): the image's rgbft in the scene's working space, row 0 at the top."""

    def __init__(self, pixels, map_type=PLANAR, interpolate=NONE, once=False, repeat=(1.0, 1.0), offset=(0.0, 0.0),
                 premultiplied=False, **kw):
        super().__init__(**kw)
        if repeat[0] <= 0.0 or repeat[1] <= 0.0:
            raise ValueError("Zero or Negative Image Repeat Vector.")
        # repeat: the image's copies across the unit square; offset: the shift, in image widths and heights
        self.repeat, self.offset = (float(repeat[0]), float(repeat[1])), (float(offset[0]), float(offset[1]))
        if map_type not in MAP_TYPES:
            raise ValueError(f"map_type {map_type} is not one of POV-Ray's image map types 0, 1, 2, 5")
        if interpolate not in INTERPOLATIONS:
            raise ValueError(f"interpolate {interpolate} is not 2, 3 or 4")
        self.pixels = np.asarray(pixels, dtype=np.float64)
        self.map_type, self.interpolate, self.once = map_type, interpolate, once
        self.premultiplied = bool(premultiplied)     # the colours are stored times their opacity

    @property
    def size(self):
        return self.pixels.shape[1], self.pixels.shape[0]

    def colours(self):
        # what a scene needs to know: whether light may pass (alpha, filter/transmit all)
        ft = self.pixels[..., 3:].reshape(-1, 2)
        return [(1.0, 1.0, 1.0, float(ft[:, 0].max()), float(ft[:, 1].max()))] + ([CLEAR] if self.once else [])

    # -- point -> image coordinates -------------------------------------------------------

    def image_coordinates(self, p):
        """(u, v, inside): pixel coordinates of pattern-space points, before wrapping."""
        x, y, z = p[:, 0], p[:, 1], p[:, 2]
        # the mappings spread the image ``repeat`` times; the wrap and ``once`` use its pixels
        width, height = self.size[0] * self.repeat[0], self.size[1] * self.repeat[1]
        inside = np.ones(len(p), dtype=bool)
        if self.map_type == PLANAR:
            if self.once:
                inside &= (x >= 0.0) & (x <= 1.0) & (y >= 0.0) & (y <= 1.0)
            u, v = np.fmod(x * width, width), np.fmod(y * height, height)
        elif self.map_type == SPHERICAL:
            length = np.sqrt(x * x + y * y + z * z)
            safe = np.where(length == 0.0, 1.0, length)
            latitude = 0.5 + np.arcsin(np.clip(y / safe, -1.0, 1.0)) / np.pi
            longitude, _ = _longitude(x / safe, z / safe)
            u, v = longitude * width, latitude * height
            inside &= length != 0.0
        elif self.map_type == CYLINDRICAL:
            if self.once:
                inside &= (y >= 0.0) & (y <= 1.0)
            v = np.fmod(y * height, height)
            length = np.sqrt(x * x + y * y + z * z)
            safe = np.where(length == 0.0, 1.0, length)
            longitude, around = _longitude(x / safe, z / safe)
            u = longitude * width
            inside &= (length != 0.0) & (around != 0.0)
        else:
            longitude, around = _longitude(x, z)
            across = around - 1.0
            r = np.sqrt(across * across + y * y)
            with np.errstate(invalid="ignore", divide="ignore"):
                phi = np.arccos(np.clip(-across / r, -1.0, 1.0))
            phi = np.where(y > 0.0, 2 * np.pi - phi, phi)
            u, v = longitude * width, phi / (2 * np.pi) * height
            inside &= around != 0.0
        width, height = self.size
        u, v = u - self.offset[0] * width + EPSILON, v - self.offset[1] * height + EPSILON
        if self.once:
            inside &= (u < width) & (v < height) & (u >= 0.0) & (v >= 0.0)
        return wrap(u, float(width)), wrap(-v, float(height)), inside

    # -- sampling ---------------------------------------------------------------------------

    def _pixel(self, u, v):
        """The pixels at integer coordinates (clamped to the edge with ``once``, else wrapped)."""
        width, height = self.size
        if self.once:
            i, j = np.clip(u, 0, width - 1).astype(np.int64), np.clip(v, 0, height - 1).astype(np.int64)
        else:
            i, j = wrap(u, float(width)).astype(np.int64), wrap(v, float(height)).astype(np.int64)
        return self.pixels[j, i]

    def sample(self, u, v):
        if self.interpolate == NONE:
            return self._pixel(u, v)
        u, v = u + 0.5, v + 0.5
        iu, iv = np.floor(u), np.floor(v)       # (u, v >= 0: the truncation POV-Ray takes)
        p, q = u - iu, v - iv
        if self.interpolate == BICUBIC:
            fu, fv = _cubic_weights(p), _cubic_weights(q)
            out = np.zeros((len(u), 5))
            for a in range(4):
                for b in range(4):
                    out += self._pixel(iu + a - 2, iv + b - 2) * (fu[a] * fv[b])[:, None]
            return out
        corners = [(iu, iv), (iu - 1, iv), (iu, iv - 1), (iu - 1, iv - 1)]
        if self.interpolate == BILINEAR:
            weights = [p * q, (1 - p) * q, p * (1 - q), (1 - p) * (1 - q)]
        else:
            inverse = [1.0 / ((1 - p) ** 2 + (1 - q) ** 2), 1.0 / (p * p + (1 - q) ** 2),
                       1.0 / ((1 - p) ** 2 + q * q), 1.0 / (p * p + q * q)]
            total = inverse[0] + inverse[1] + inverse[2] + inverse[3]
            weights = [w / total for w in inverse]
        out = np.zeros((len(u), 5))
        for (cu, cv), w in zip(corners, weights):
            out += self._pixel(cu, cv) * w[:, None]
        return out

    def pattern_colors(self, p, surface=None):
        u, v, inside = self.image_coordinates(np.asarray(p, dtype=np.float64))
        out = np.empty((len(p), 5))
        out[:] = CLEAR
        if inside.any():
            out[inside] = self.sample(u[inside], v[inside])
            if self.premultiplied:
                out[inside] = straight(out[inside])
        return out


def straight(rgbft):
    """Premultiplied colours (N, 5) made straight: divided by the opacity 1 - transmit where it is
    above POV-Ray's EPSILON (its image_map leaves the others as they are).  POV-Ray's colours are
    single precision here, so a blend a hair below transmit 1 counts as 1."""
    colour = rgbft.astype(np.float32)
    opacity = np.float32(1.0) - colour[:, 4]
    keep = opacity > EPSILON
    colour[keep, :3] /= opacity[keep, None]
    return colour.astype(np.float64)


def _cubic_weights(p):
    """The four bicubic weights of the pixels at -2 .. +1 from the sample, POV-Ray's (Catmull-Rom)."""
    q = 1 - p
    return (-0.5 * p * q * q, 0.5 * q * (q * (3 * p + 1) + 1), 0.5 * p * (p * (3 * q + 1) + 1), -0.5 * q * p * p)


# -- reading an image as POV-Ray decodes it ---------------------------------------------------

def png_gamma(path):
    """A PNG file's own statement of its encoding: "srgb", a decoding exponent (from gAMA), or
    None (no sRGB or gAMA chunk); None for other files."""
    with open(path, "rb") as f:
        data = f.read(1 << 16)
    if not data.startswith(b"\x89PNG\r\n\x1a\n"):
        return None
    at = 8
    while at + 8 <= len(data):
        length = int.from_bytes(data[at:at + 4], "big")
        kind = data[at + 4:at + 8]
        if kind == b"sRGB":
            return "srgb"
        if kind == b"gAMA" and length == 4:
            encoding = int.from_bytes(data[at + 8:at + 12], "big") / 100000.0
            return 1.0 / encoding if encoding > 0 else None
        if kind in (b"IDAT", b"IEND"):
            return None
        at += 12 + length
    return None


def is_palette_png(path) -> bool:
    with open(path, "rb") as f:
        head = f.read(26)
    return head.startswith(b"\x89PNG\r\n\x1a\n") and len(head) == 26 and head[25] == 3


def image_placement(items) -> dict:
    """The ``repeat`` and ``offset`` of an image's options (a dict of them) as ImageMap's keywords."""
    return {"repeat": items.get("repeat", (1.0, 1.0)), "offset": items.get("offset", (0.0, 0.0))}


def is_indexed_image(path) -> bool:
    """Whether the file holds palette indices (a palette PNG, GIF, 8-bit BMP ...), as Pillow reads it."""
    try:
        with open_picture(path) as picture:
            return picture.mode in ("P", "PA")
    except OSError:
        return False


def palette_size(path) -> int:
    """The number of entries in an image's palette (0 without one)."""
    with open_picture(path) as picture:
        palette = picture.getpalette() if picture.mode in ("P", "PA") else None
    return 0 if palette is None else len(palette) // 3


EXR_MAGIC, TIFF_MAGICS = b"\x76\x2f\x31\x01", (b"II*\x00", b"MM\x00*")


def _magic(path) -> bytes:
    with open(path, "rb") as f:
        return f.read(4)


def stores_premultiplied(path) -> bool:
    """Whether POV-Ray holds a file's colours premultiplied by alpha unless told otherwise: OpenEXR
    and TIFF say their alpha is associated; PNG, TGA, BMP and the rest are read straight."""
    head = _magic(path)
    return head == EXR_MAGIC or head in TIFF_MAGICS


def image_pixels(path, decode=None, encode_gamma=1.0, filter_all=0.0, transmit_all=0.0):
    """The image's rgbft (H, W, 5) as POV-Ray holds it: channel values in [0, 1] as the file stores
    them (TIFF's premultiplied, as libtiff gives them to POV-Ray), decoded by
    ``decode`` ("srgb", an exponent, or None: as stored), raised to 1/``encode_gamma`` (the
    scene's working gamma), transmit 1 - alpha; ``filter all`` and ``transmit all`` added
    (replacing the palette's for a palette image, as POV-Ray writes them into its palette)."""
    colour, alpha = read_colour_alpha(path, unassociated=_magic(path) not in TIFF_MAGICS)
    if decode == "srgb":
        colour = srgb_decode(colour)
    elif decode is not None:
        colour = colour ** decode
    if encode_gamma != 1.0:
        colour = colour ** (1.0 / encode_gamma)
    pixels = np.zeros(colour.shape[:2] + (5,))
    pixels[..., :3] = colour
    if alpha is not None:
        pixels[..., 4] = 1.0 - alpha
    if is_palette_png(path):
        if filter_all:
            pixels[..., 3] = filter_all
        if transmit_all:
            pixels[..., 4] = transmit_all
    else:
        pixels[..., 3] += filter_all
        pixels[..., 4] += transmit_all
    return pixels



def palette_indices(path) -> np.ndarray | None:
    """The palette index (H, W) of each pixel of a palette PNG, None for other files: what
    ``use_index`` reads.  (Pillow, which matplotlib brings, keeps the indices; OpenImageIO
    gives only the colours.)"""
    if not is_palette_png(path):
        return None
    with open_picture(path) as picture:
        return np.asarray(picture, dtype=np.int64)
