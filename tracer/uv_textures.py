"""uv_mapping on a patterned texture (a texture_map, material_map or average, as written or
declared): POV-Ray's UV_MAP_PATTERN texture (``texture { uv_mapping ... }``), or an object's
uv_mapping flag over such a texture, evaluates the whole texture from the surface's <u, v, 0>
instead of the point: the map's pattern there, through its own transforms and warps, and its
entries at the point the pattern saw, as for any map (``tracer/layers.py`` expands it).

Layered and plain textures need no wrapper (``uv_mapping.uv_mapped_texture`` maps each layer's
pigment and normal).  Normals inside a uv-mapped map are refused: how POV-Ray turns them (uv
space as world space, or the uv texture's own frame) is not reproduced for map entries yet.
"""
from __future__ import annotations

import numpy as np

NO_SURFACE = "The 'uv_mapping' pattern cannot be used as part of a pigment function!"
NORMALS_INSIDE = "uv_mapping of a texture_map, material_map or average whose entries have a normal is not supported yet"


def uv_points(uv) -> np.ndarray:
    """The points <u, v, 0> (N, 3) a uv-mapped pattern is evaluated at."""
    uv = np.asarray(uv, np.float64).reshape(-1, 2)
    return np.column_stack([uv, np.zeros(len(uv))])


class UVMappedComposite:
    """A patterned texture ``inner`` evaluated from <u, v, 0>: its own transforms act on the uv
    point, the object's transforms after it do not (POV-Ray does not warp a uv-mapped point)."""

    def __init__(self, inner):
        if any(layer.normal is not None for layer in inner.plain()):
            raise ValueError(NORMALS_INSIDE)
        self.inner = inner

    @property
    def interior(self):
        return self.inner.interior

    @interior.setter
    def interior(self, value):
        self.inner.interior = value

    def copy(self) -> "UVMappedComposite":
        return UVMappedComposite(self.inner.copy())

    def transformed(self, t) -> "UVMappedComposite":
        return self             # (later transforms never reach the uv point)

    @property
    def normal(self):
        return None

    def plain(self):
        return self.inner.plain()

    def point_for_entries(self, p, surface=None):
        """(no value, the points <u, v, 0> of the hits) where the inner texture is evaluated."""
        if surface is None or surface.uv is None:
            raise ValueError(NO_SURFACE)
        return None, uv_points(surface.uv)
