"""uv_mapping on a patterned texture (a texture_map, material_map or average, as written or
declared): POV-Ray's UV_MAP_PATTERN texture (``texture { uv_mapping ... }``), or an object's
uv_mapping flag over such a texture, evaluates the whole texture from the surface's <u, v, 0>
instead of the point: the map's pattern there, through its own transforms and warps, and its
entries at the point the pattern saw, as for any map (``tracer/layers.py`` expands it).

Layered and plain textures need no wrapper (``uv_mapping.uv_mapped_texture`` maps each layer's
pigment and normal).  The entries' normals turn as POV-Ray turns a patterned texture's normals
(trace.cpp: into each enclosing pattern's space by its transforms, perturbed, and back): through
the inner texture's own transforms into uv space, and from there to world space through the
transforms applied after a ``texture { uv_mapping ... }`` (``framed``: the wrapper's own); under
an object's uv_mapping flag no transform reaches the texture, and uv space stands for world space.
"""
from __future__ import annotations

import numpy as np

from .transform import IDENTITY

NO_SURFACE = "The 'uv_mapping' pattern cannot be used as part of a pigment function!"


def uv_points(uv) -> np.ndarray:
    """The points <u, v, 0> (N, 3) a uv-mapped pattern is evaluated at."""
    uv = np.asarray(uv, np.float64).reshape(-1, 2)
    return np.column_stack([uv, np.zeros(len(uv))])


class UVMappedComposite:
    """A patterned texture ``inner`` evaluated from <u, v, 0>: its own transforms act on the uv
    point, the object's transforms after it do not (POV-Ray does not warp a uv-mapped point).
    ``later``: the transforms applied after it, which turn the entries' normals where ``framed``."""

    def __init__(self, inner, framed=False, later=IDENTITY):
        self.inner = inner
        self.framed = framed
        self.later = later

    @property
    def interior(self):
        return self.inner.interior

    @interior.setter
    def interior(self, value):
        self.inner.interior = value

    def copy(self) -> "UVMappedComposite":
        return UVMappedComposite(self.inner.copy(), self.framed, self.later)

    def transformed(self, t) -> "UVMappedComposite":
        """Later transforms never reach the uv point; they turn a framed one's normals."""
        return UVMappedComposite(self.inner, self.framed, self.later.then(t))

    @property
    def normal(self):
        return self.inner.normal

    def normal_space(self):
        """The transform from uv space to the space the wrapper's point is resolved in, or None
        where uv space stands for world space (an object's uv_mapping flag)."""
        return self.later if self.framed else None

    def plain(self):
        return self.inner.plain()

    def point_for_entries(self, p, surface=None):
        """(no value, the points <u, v, 0> of the hits) where the inner texture is evaluated."""
        if surface is None or surface.uv is None:
            raise ValueError(NO_SURFACE)
        return None, uv_points(surface.uv)
