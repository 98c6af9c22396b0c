"""Textures made of textures: layers, texture maps and averages (POV-Ray 3.7's rules).

A plain texture (``tracer.scene.Texture``) is one pigment, finish and normal.
Three kinds are built from others:

* ``Layered``: plain textures stacked, the top first.  Each layer is lit with
  its own finish and normal; what a layer's pigment lets through (filter and
  transmit) shows the layers below it, and what all of them let through shows
  what lies behind the surface (``tracer/layers.py`` composites them).
* ``TextureMap``: a pattern's value picks whole textures from a map and blends
  the two around it, each lit completely (reflection and refraction too).
* ``Average`` (``texture { average texture_map { [w T] ... } }``): every entry's
  lit colour, weighted by its w.

The entries of a map (plain, layered or maps themselves) are evaluated at the
point the map's pattern saw, after its transforms, warps and turbulence, so a
map's transforms move its entries too.
"""
from __future__ import annotations

import copy

import numpy as np

from .blob_textures import BlobTextures
from .composite_texture import MadeOfTextures
from .cutaway_textures import CutawayTextures
from .patterns.warps import WarpedSpace
from .transform import IDENTITY, Transform
from .uv_textures import UVMappedComposite
from .vertex_textures import VertexTextures


class Layered(MadeOfTextures):
    """Plain textures on top of each other: ``layers[0]`` is the top one.

    ``interior`` is the object's (POV-Ray keeps it with the object, povc with
    the texture, as for a plain one).
    """

    def __init__(self, layers, interior=None):
        if len(layers) < 2:
            raise ValueError("a layered texture has at least two layers")
        self.layers = list(layers)
        self.interior = interior

    def copy(self) -> "Layered":
        return Layered([t.copy() for t in self.layers], self.interior)

    def transformed(self, t: Transform) -> "Layered":
        """Every layer moved by ``t`` (as an object's transform moves its texture)."""
        return Layered([layer.transformed(t) for layer in self.layers], self.interior)

    @property
    def textures(self) -> list:
        """Its layers, the top first."""
        return list(self.layers)


class TextureMap(MadeOfTextures):
    """A pattern (a ``PatternPigment``: its value, transforms and turbulence; its colours unused)
    choosing among whole textures at pattern values, blended linearly in between.

    ``entries`` are (value, texture) in the order written, searched as POV-Ray searches them
    (``patterns.maps.blend_entries``: it keeps entries out of order as they are).
    """

    def __init__(self, pattern, entries, interior=None):
        if not entries:
            raise ValueError("a texture_map needs at least one entry")
        self.pattern = pattern
        self.entries = [(float(v), t) for v, t in entries]
        self.interior = interior

    @property
    def values(self) -> np.ndarray:
        return np.array([v for v, _ in self.entries])

    @property
    def textures(self) -> list:
        return [t for _, t in self.entries]

    def copy(self) -> "TextureMap":
        return TextureMap(self.pattern.copy(), [(v, t.copy()) for v, t in self.entries], self.interior)

    def transformed(self, t: Transform) -> "TextureMap":
        """The pattern moved by ``t``; the entries follow the point it hands them."""
        out = copy.copy(self)
        out.pattern = self.pattern.transformed(t)
        return out

    def point_for_entries(self, p, surface=None):
        """(the pattern's values (N,), the point its entries are evaluated at (N, 3)) at texture-space points."""
        return self.pattern.values_and_point(p, surface)


class Average(MadeOfTextures, WarpedSpace):
    """Textures averaged by weight (``average`` with a ``texture_map`` of [weight texture]).

    ``transform`` (and ``warps``, as a pattern's: ``WarpedSpace``) map the average's space to
    its parent's; the entries are evaluated in the average's space.  ``classic_turbulence``: its own
    turbulence (a ``TurbulenceWarp``), applied after every warp, as POV-Ray keeps it last.
    """
    classic_turbulence = None

    def __init__(self, entries, transform: Transform = IDENTITY, interior=None):
        if not entries:
            raise ValueError("an average texture needs a texture_map with at least one entry")
        self.entries = [(float(w), t) for w, t in entries]
        total = sum(w for w, _ in self.entries)
        if total == 0:
            raise ValueError("the weights of an average texture add up to 0")
        self.transform = transform
        self.interior = interior

    @property
    def weights(self) -> np.ndarray:
        w = np.array([w for w, _ in self.entries])
        return w / w.sum()

    @property
    def textures(self) -> list:
        return [t for _, t in self.entries]

    def copy(self) -> "Average":
        out = copy.copy(self)
        out.entries = [(w, t.copy()) for w, t in self.entries]
        return out

    def transformed(self, t: Transform) -> "Average":
        out = copy.copy(self)
        out.transform = self.transform.then(t)
        return out

    def point_for_entries(self, p, surface=None):
        return None, self.warped_point(p, () if self.classic_turbulence is None else (self.classic_turbulence,))


# (the last four: their own modules)
COMPOSITES = (Layered, TextureMap, Average, VertexTextures, BlobTextures, UVMappedComposite, CutawayTextures)


def is_composite(texture) -> bool:
    return isinstance(texture, COMPOSITES)
