"""The normals a hit is shaded with and mirrored about: the textures' normal patterns tilting the
surface's own normal, and mirror directions that keep above the surface as POV-Ray keeps them.
"""
from __future__ import annotations

import numpy as np

from . import lighting as L
from .normals import perturb
from .pigments import texture_ids
from .prepared_scene import PreparedScene
from .uv_mapping import UVMappedNormal, NO_SURFACE, uv_points


def reflect(d, n, raw=None):
    """Mirror directions of ``d`` about normals ``n`` (not normalised).

    With a tilted normal ``n`` and the surface's own ``raw`` normal (both
    facing the ray), a reflection that would go below the surface is fixed
    as POV-Ray does: mirrored about the raw normal instead when the tilted
    normal faces away from the ray, else mirrored once more about the raw normal.
    """
    r = d - 2.0 * L.dot(d, n)[:, None] * n
    if raw is None:
        return r
    below = L.dot(r, raw)
    bad = below < 0.0
    if bad.any():
        b = np.nonzero(bad)[0]
        rb, nb, db, wb = r[b], n[b], d[b], raw[b]
        inside = L.dot(rb, nb) < 0.0
        again = rb - 2.0 * below[b][:, None] * wb
        plain = db - 2.0 * L.dot(db, wb)[:, None] * wb
        r[b] = np.where(inside[:, None], plain, again)
    return r


def perturbed_normals(ps: PreparedScene, tex, ppoint, normal, uv=None) -> np.ndarray:
    """Unit normals (N, 3) tilted by the textures' normal patterns (the others as they are); ``uv``
    (N, 2) the shapes' uv there, for uv-mapped normals."""
    out = normal.copy()
    for tid in texture_ids(tex):
        frame = ps.normal_frames.get(int(tid))
        if frame is None:
            continue
        sel = tex == tid
        texture = ps.table.textures[tid]
        pattern = texture.normal
        if isinstance(pattern, UVMappedNormal):
            # at <u, v, 0>, through its own transforms only, uv space standing for world space
            if uv is None:
                raise ValueError(NO_SURFACE)
            inner = pattern.inner
            q = inner.transform.inverse_point(uv_points(uv[sel]))
            chain = inner.transform.then(texture.transform).then(frame) if pattern.framed else inner.transform
            out[sel] = perturb(inner, chain, normal[sel], q, ps.settings.noise_generator)
            continue
        to_texture = pattern.transform.then(texture.transform)
        q = to_texture.inverse_point(ppoint[sel])
        out[sel] = perturb(pattern, to_texture.then(frame), normal[sel], q, ps.settings.noise_generator,
                           None if uv is None else uv[sel])
    return out
