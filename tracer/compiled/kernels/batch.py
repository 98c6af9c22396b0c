"""The primitives' kernels over arrays of rays, for the batch (numpy) path of the tracer.

``tracer.shapes.base.Primitive.crossings`` and ``local_normal`` call these, so the
numpy stages (CSG of shapes the kernels do not flatten, ``povc ray``) use the
very functions the compiled kernels use: one definition of each primitive.
"""
import numpy as np

from ..layout import INF, MAX_CROSSINGS
from .primitives import local_crossings, local_normal


def primitive_crossings(kind, par, o, d, out_t, out_part, out_start):
    """Every crossing of each ray (``o``, ``d`` in the primitive's space, one row ``par``) into
    ``out_t`` (inf padded) and ``out_part``; whether each starts inside into ``out_start``."""
    ts = np.empty(MAX_CROSSINGS)
    parts = np.empty(MAX_CROSSINGS, np.int64)
    width = out_t.shape[1]
    for r in range(o.shape[0]):
        n, start = local_crossings(kind, par, 0, o[r, 0], o[r, 1], o[r, 2], d[r, 0], d[r, 1], d[r, 2], ts, parts)
        for k in range(width):
            out_t[r, k] = ts[k] if k < n else INF
            out_part[r, k] = parts[k] if k < n else 0
        out_start[r] = 1 if start else 0


def primitive_normals(kind, par, p, part, out):
    """The normal at each point ``p`` (the primitive's space) on surface ``part`` into ``out``."""
    for r in range(p.shape[0]):
        out[r, 0], out[r, 1], out[r, 2] = local_normal(kind, par, 0, p[r, 0], p[r, 1], p[r, 2], part[r])
