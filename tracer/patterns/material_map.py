"""material_map: an image whose pixels choose whole textures, as POV-Ray 3.7's material_map() does.

The point goes through the map's transforms, then to image coordinates as
an image_map's does (``image_map.ImageMap``: map_type, once, interpolate).
There a palette image gives its palette index, any other image its red
channel (as stored, no gamma) times 255, truncated; a point off a ``once``
image gets texture 0.  A number above the count of textures wraps around
by it, the count itself gives the last texture.  The chosen texture is
evaluated at the point in the map's space, as a texture_map's entries are
(``tracer/textures.TextureMap``, whose pattern ``MaterialIndex`` is).
"""
from __future__ import annotations

import numpy as np

from .image_map import ImageMap
from .pigments import Pigment


class MaterialIndex(Pigment):
    """The number (0 .. count - 1) of the texture a material_map's ``image`` picks at each point.

    ``image`` holds the pixels as stored (red in [0, 1]) and in its filter
    channel the palette index, or -1 for an image without a palette, so that
    interpolation blends the index as POV-Ray does: an image without a
    palette then blends -1s, and where their weights add up to just above -1
    the truncated index is 0 rather than -1, which picks texture 0.
    """

    def __init__(self, image: ImageMap, count: int, **kw):
        super().__init__(**kw)
        if count < 1:
            raise ValueError("a material_map needs at least one texture")
        self.image, self.count = image, int(count)

    def numbers(self, q) -> np.ndarray:
        """Texture numbers (N,) as floats at points (N, 3) in the map's space."""
        u, v, inside = self.image.image_coordinates(np.asarray(q, dtype=np.float64))
        out = np.zeros(len(q))
        if inside.any():
            sample = self.image.sample(u[inside], v[inside])
            index = np.trunc(sample[:, 3])
            # POV-Ray keeps colours in single precision, then scales red by 255 in double
            red = np.trunc(sample[:, 0].astype(np.float32).astype(np.float64) * 255.0)
            out[inside] = np.where(index == -1.0, red, index)
        out = np.where(out > self.count, np.fmod(out, self.count), out)
        return np.minimum(out, self.count - 1)

    def values_and_point(self, p, surface=None):
        """(texture numbers (N,), the point in the map's space (N, 3)) at texture-space points."""
        q = self.pattern_point(p)
        return self.numbers(q), q
