"""double_illuminate: a surface lit from both sides (POV-Ray's DOUBLE_ILLUMINATE_FLAG).

POV-Ray lights a surface only by the lights on the side its normal faces
(the normal turned toward the viewer), unless the object is
double-illuminated: then every light counts, its diffuse term taken with the
cosine's absolute value (trace.cpp's ComputeOneDiffuseLight and
ComputeDiffuseColour), its highlights as usual.  The flag on a CSG object or
``object { }`` covers everything in it.

povc shades by texture id, so each shape under the flag gets a texture id of
its own (its own texture, else a copy of the one it inherits:
``tracer/inherited_textures.py``), and ``lit_both_sides`` marks those ids (and
their layers and interior textures).  ``light_reaching.shade`` lights such hits
twice: with the normal as it is and every light counted (the lights behind
give no diffuse light there, the kernel's cosine being clipped at 0, but
their highlights are POV-Ray's, taken with that normal), then with the normal
turned and the lights behind alone, for their diffuse light only
(``diffuse_only``: no highlights, iridescence or crand, already had).
"""
from __future__ import annotations

import numpy as np

from .compiled.layout import FINISH
from .csg import CSG
from .inherited_textures import resolve_inherited
from .instance import Instance

def _flagged(node) -> bool:
    return bool(getattr(node, "double_illuminate", False))


def _shape(node) -> bool:
    return not isinstance(node, (CSG, Instance)) and not node.children()


def give_own_textures(objects, default_texture) -> None:
    """Mark every shape under a double_illuminate flag (``node.lit_both_sides``) and give it a texture
    of its own."""

    def resolve(node, base):
        node.texture, node.lit_both_sides = base, True

    resolve_inherited(objects, default_texture, lambda node, flagged: flagged and _shape(node), resolve,
                      flag=_flagged, unresolve=lambda node: node.__dict__.pop("lit_both_sides", None))


def lit_both_sides(nodes, count, composites, inside_texture) -> np.ndarray | None:
    """Per texture id (``count`` of them), whether its surfaces are double-illuminated; None if none is."""
    ids = {node.texture_id for node in nodes if getattr(node, "lit_both_sides", False) and node.texture_id >= 0}
    if not ids:
        return None
    out = np.zeros(count, bool)
    for tid in ids:
        out[tid] = out[inside_texture[tid]] = True
    for layer, owner in composites.owners.items():
        out[layer] |= out[owner]
    return out


def diffuse_only(table, tex):
    """The finish rows (N, FINISH.WIDTH) of textures ``tex`` for lighting their lights behind: no
    iridescence and no crand (both taken when they were lit the first time)."""
    rows = np.array(table.finish[tex], dtype=np.float64)
    rows[:, FINISH.IRID] = 0.0
    rows[:, FINISH.CRAND] = 0.0
    return rows
