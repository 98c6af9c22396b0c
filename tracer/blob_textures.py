"""Textures of single blob components: blended by the components' field weights (POV-Ray's blob.cpp).

``blob { sphere { c, r, s texture { T } } ... }`` gives one component its own
texture.  At a point of the surface, every component whose reach holds the
point weighs in with |its field there| (s (1 - d^2 / R^2)^2, d measured in the
component's own space, as ``tracer.shapes.blob.field`` sums them); the weights
are normalised to add up to 1, those below adc_bailout are dropped (POV-Ray
skips them after normalising), and each component shows its own texture or,
without one, the blob's.  Each texture is lit completely and the lit colours
are summed by weight, as for an ``average`` texture (``tracer/layers.py``).

The blob's texture is the one it was given, else its nearest textured
ancestor's, else the scene's default (POV-Ray copies a parent's texture into a
child that has none before the render).  ``bake`` resolves that when a scene
is prepared (``tracer/inherited_textures.py``) and gives each textured blob a
``BlobTextures`` composite in its parent's space.
"""
from __future__ import annotations

import copy

import numpy as np

from .composite_texture import MadeOfTextures
from .inherited_textures import resolve_inherited
from .shapes.blob import (APEX_CAP, BASE_CAP, C0, C1, C2, CENTRE, CYLINDER_COMPONENT, ELLIPSOID_COMPONENT,
                          INVERSE, KIND, LENGTH, RADIUS2, SPHERE_COMPONENT, STRIDE, Blob)
from .transform import Transform


class TexturedBlob(Blob):
    """A blob some of whose components carry a texture (``component.texture``, in the blob's parent
    space, like the blob's own; None: the blob's).  Transforms of the blob move them too."""

    def __init__(self, components=(), threshold=1.0, sturm=False, **kw):
        super().__init__(components, threshold, sturm, **kw)

    def transformed(self, t: Transform) -> "TexturedBlob":
        super().transformed(t)
        for part in self.components:
            if getattr(part, "texture", None) is not None:
                part.texture = part.texture.transformed(t)
        return self


def element_densities(numbers: np.ndarray, p: np.ndarray) -> np.ndarray:
    """|field| (N, E) of each kernel element (rows of ``Blob.more_parameters``, (E, STRIDE)) at blob-space
    points ``p`` (N, 3): nonzero only inside its reach (a sphere's open, the others' closed, a cylinder
    between its end planes, a cap beyond its own), as blob.cpp's calculate_element_field."""
    out = np.zeros((len(p), len(numbers)))
    for e, row in enumerate(numbers):
        kind = int(row[KIND])
        if kind == SPHERE_COMPONENT:
            q = p
        else:
            inv = row[INVERSE:INVERSE + 12].reshape(3, 4)
            q = p @ inv[:, :3].T + inv[:, 3]
        if kind in (SPHERE_COMPONENT, ELLIPSOID_COMPONENT):
            q = q - row[CENTRE:CENTRE + 3]
            d2 = np.einsum("ij,ij->i", q, q)
            near = d2 < row[RADIUS2]
        elif kind == CYLINDER_COMPONENT:
            d2 = q[:, 0] ** 2 + q[:, 1] ** 2
            near = (q[:, 2] >= 0.0) & (q[:, 2] <= row[LENGTH]) & (d2 <= row[RADIUS2])
        else:
            z = q[:, 2] - (row[LENGTH] if kind == APEX_CAP else 0.0)
            d2 = q[:, 0] ** 2 + q[:, 1] ** 2 + z * z
            side = z <= 0.0 if kind == BASE_CAP else z >= 0.0
            near = side & (d2 <= row[RADIUS2])
        value = d2 * (d2 * row[C0] + row[C1]) + row[C2]
        out[:, e] = np.where(near, np.abs(value), 0.0)
    return out


class BlobTextures(MadeOfTextures):
    """The composite a textured blob's hits resolve to: one entry per distinct texture, weighted by
    ``weights_at`` (the shares of the kernel elements showing it; a cylinder's caps show its texture).
    ``textures``: each element's.  ``transform``: blob space -> the space of its points (the blob's
    parent's)."""

    def __init__(self, numbers, textures, transform: Transform, bailout: float, interior=None):
        self.numbers = np.asarray(numbers, dtype=np.float64).reshape(-1, STRIDE)
        distinct = {}
        self.element_entry = np.array([distinct.setdefault(id(t), len(distinct)) for t in textures], np.int64)
        self.entries = list({id(t): t for t in textures}.values())
        self.transform = transform
        self.bailout = float(bailout)
        self.interior = interior

    def transformed(self, t: Transform) -> "BlobTextures":
        out = copy.copy(self)
        out.entries = [e.transformed(t) for e in self.entries]
        out.transform = self.transform.then(t)
        return out

    def weights_at(self, p: np.ndarray) -> np.ndarray:
        """Each entry's share (N, E) at points ``p`` (N, 3) of the blob's parent space."""
        w = element_densities(self.numbers, self.transform.inverse_point(p))
        total = w.sum(axis=1, keepdims=True)
        w = np.divide(w, total, out=np.zeros_like(w), where=total > 0)
        w = np.where(w < self.bailout, 0.0, w)
        out = np.zeros((len(p), len(self.entries)))
        for e, k in enumerate(self.element_entry):
            out[:, k] += w[:, e]
        return out

    def point_for_entries(self, p, surface=None):
        return self.weights_at(p), p


def bake(objects, default_texture, bailout: float) -> None:
    """Give every ``TexturedBlob`` under ``objects`` its ``BlobTextures`` (see the module's text)."""

    def resolve(blob, base):
        textures = [base if getattr(part, "texture", None) is None else part.texture for _, part in blob._elements]
        numbers = np.asarray(blob.more_parameters(), dtype=np.float64)
        blob.texture = BlobTextures(numbers, textures, blob.transform, bailout, getattr(base, "interior", None))

    resolve_inherited(objects, default_texture, lambda node, flagged: isinstance(node, TexturedBlob), resolve)
