"""Interpolated vertex textures: a texture at each corner of a mesh triangle, blended across it.

A mesh ``triangle { ... texture_list { T1 T2 T3 } }`` or a mesh2 face with
three texture indices has a texture per corner.  POV-Ray (mesh.cpp,
Determine_Textures) shades such a hit as a weighted list of the three
textures, each lit completely, with the weights of the hit point's corners
(1 minus its Calculate_Smooth_T: the barycentric weights), divided by their
sum, in single precision.  So the triangles of a mesh that have them are a
part of the mesh whose texture is a ``VertexTextures``: the distinct
textures and, for each face of the part as written, which of them sits at
each corner.  The hit's face and corner weights come with its surface
(``Surface.corners``, found by ``tracer/uv_coords.py``); ``tracer/layers.py``
expands the texture into weighted entries like an average's.
"""
from __future__ import annotations

import copy

import numpy as np

from .composite_texture import MadeOfTextures
from .patterns.warps import WarpedSpace
from .transform import IDENTITY, Transform

NO_FACE = "interpolated vertex textures need the mesh triangle hit, which povc does not find here"


class VertexTextures(MadeOfTextures, WarpedSpace):
    """``textures`` (K) at the corners of a mesh part's faces: ``corners`` (faces, 3) the index
    into ``textures`` of each written corner.  ``transform`` maps its space (the mesh's, where its
    textures were given) to its parent's, as an average's."""

    def __init__(self, textures, corners, transform: Transform = IDENTITY, interior=None):
        self.entries = list(textures)
        self.corners = np.asarray(corners, np.int64).reshape(-1, 3)
        if len(self.corners) and (self.corners.min() < 0 or self.corners.max() >= len(self.entries)):
            raise ValueError("a vertex texture index is out of range")
        self.transform = transform
        self.interior = interior

    def transformed(self, t: Transform) -> "VertexTextures":
        out = copy.copy(self)
        out.transform = self.transform.then(t)
        return out

    def point_for_entries(self, p, surface=None):
        return None, self.warped_point(p)

    def shares(self, surface) -> np.ndarray:
        """(N, K): each texture's weight at the hits ``surface`` (their face and corner weights),
        normalised as POV-Ray does in single precision."""
        if surface is None or surface.corners is None or np.any(surface.corners[:, 0] < 0):
            raise ValueError(NO_FACE)
        face = surface.corners[:, 0].astype(np.int64)
        beyond = (1.0 - surface.corners[:, 1:]).astype(np.float32)        # POV-Ray's t, single precision
        weights = (1.0 - beyond.astype(np.float64)).astype(np.float32)
        total = (1.0 / weights.sum(axis=1, dtype=np.float32)).astype(np.float32)
        weights = (weights * total[:, None]).astype(np.float64)
        out = np.zeros((len(face), len(self.entries)))
        rows = np.arange(len(face))
        for c in range(3):
            np.add.at(out, (rows, self.corners[face, c]), weights[:, c])
        return out


def hit_corners(ps, leaf, origin, direction, point):
    """(N, 4) the mesh face hit and its corner weights (``UVCoordinates.mesh_corners``) in a scene
    with interpolated vertex textures; None in others."""
    if ps.mesh_places is None:
        return None
    return ps.mesh_places.mesh_corners(leaf, origin, direction, point)
