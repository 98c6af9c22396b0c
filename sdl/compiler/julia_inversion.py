"""A julia fractal's inversion as POV-Ray 3.7 keeps it: lost at every transform.

POV-Ray 3.7's fractal holds its inversion in a field of its own, which its box
computation clears, and it computes its box at the end of its block (so an
``inverse`` written inside ``julia_fractal { }`` is lost) and again at every
transform that reaches it (translate, rotate, scale, matrix, even by 0).  A
julia fractal subtracted by a difference, or below an ``inverse``, is inverted
only until something transforms it: ``difference { box { } julia_fractal { }
rotate 0 }`` is the box and the fractal intersected.

povc inverts at trace time (a node's ``inverse``, a difference's subtracted
members: ``tracer/point_csg.py``), so a julia fractal's polarity there is the
parity of the inversions on its path.  When a transform reaches a subtree,
``forget_julia_inversions`` turns each julia fractal below whose parity up to
the transformed node is odd by its own ``inverse``, so the parity is even from
there up, as POV-Ray's cleared field; inversions above, applied later, count
as before.  A shared object (placed by ``object { }``) is copied first, so
other placements keep theirs.
"""
from __future__ import annotations

import copy

from tracer.clip import Bounded, Clipped
from tracer.csg import CSG, Difference
from tracer.instance import Instance
from tracer.shapes.julia import JuliaFractal


def _inverted_below(node, parity: bool) -> bool:
    """Whether some julia fractal under ``node`` is inverted by an odd number of inversions from
    itself up to ``node`` (``parity``: those above ``node`` already counted, its own not)."""
    parity ^= bool(node.inverse)
    if isinstance(node, JuliaFractal):
        return parity
    return any(_inverted_below(child, parity ^ flipped) for child, flipped in _members(node))


def _members(node):
    """(child, whether ``node`` inverts it) for the children that carry its inside."""
    if isinstance(node, CSG):
        return [(item, isinstance(node, Difference) and k > 0) for k, item in enumerate(node.items)]
    if isinstance(node, (Instance, Clipped, Bounded)):
        return [(node.target, False)]
    return []


def _reset(node, parity: bool) -> None:
    parity ^= bool(node.inverse)
    if isinstance(node, JuliaFractal):
        if parity:
            node.inverse = not node.inverse
        return
    if isinstance(node, (Instance, Clipped, Bounded)) and _inverted_below(node.target, parity):
        if isinstance(node, Instance):
            node.target = copy.deepcopy(node.target)        # this placement's own copy
        _reset(node.target, parity)
        return
    if isinstance(node, CSG):
        changed = False
        for child, flipped in _members(node):
            if _inverted_below(child, parity ^ flipped):
                _reset(child, parity ^ flipped)
                changed = True
        if changed:
            node.forget_layout()


def forget_julia_inversions(node) -> None:
    """After a transform of ``node``: every julia fractal below it no longer inverted by the
    inversions from itself up to ``node`` (see the module's text)."""
    if _inverted_below(node, False):
        _reset(node, False)


def set_up_julia(node) -> None:
    """At the end of a ``julia_fractal { }`` block: its inversion cleared, as POV-Ray's set-up
    clears it (``node``: the fractal, or the clipped or bounded object holding it)."""
    while isinstance(node, (Clipped, Bounded)):
        node = node.target
    if isinstance(node, JuliaFractal):
        node.inverse = False
