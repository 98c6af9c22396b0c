"""no_radiosity: objects radiosity's sample rays do not see (POV-Ray's NO_RADIOSITY_FLAG).

POV-Ray's sample rays, and the rays they spawn (mirrored, refracted: they keep the flag), pass
through an object marked ``no_radiosity`` as if it were not there; every other ray sees it, and
shadow rays (never radiosity rays, even from a sample ray's hit) are blocked by it.  A flag on an
object holds for everything in it; a union's marked members are left out of the union's copy
here (the SDL refuses the flag on a member of another CSG).

The sample rays find their hits in their own set of objects (``RadiosityObjects``: the compiled
rows and numpy nodes of the scene without the marked objects, the same nodes and texture ids),
chosen by ``integrator.closest_hit`` while radiosity samples.
"""
from __future__ import annotations

from .csg import Union
from .flat import FlatPrimitives, split_flat
from .instance import Instance
from .node import walk
from .visibility import pruned, visible_to


def unseen(node) -> bool:
    """Whether the node itself is marked no_radiosity (an ``object { }`` copy: its target too)."""
    return bool(getattr(node, "no_radiosity", False)) or (isinstance(node, Instance) and unseen(node.target))


class RadiosityObjects:
    """The objects radiosity's sample rays see, as ``integrator.closest_hit`` reads a prepared
    scene's: ``flat`` (compiled rows, or None), ``general_root`` and ``general_seen``."""

    def __init__(self, objects, kernels, hidden):
        self.flat, general = None, objects
        if kernels is not None:
            rows, rest = split_flat(objects, instancing=True, keep_leaves=True)
            if rows:
                self.flat, general = FlatPrimitives(rows, kernels), rest
        self.general_root = Union(general)
        if hidden:
            self.general_seen = {False: Union(visible_to(general, False)), True: Union(visible_to(general, True))}


def radiosity_objects(objects, kernels, hidden) -> RadiosityObjects | None:
    """What radiosity's sample rays see of the scene's ``objects``; None when no object is marked."""
    if not any(unseen(n) for n in walk(objects)):
        return None
    seen = lambda node: not unseen(node)
    kept = [c for c in (pruned(o, seen) for o in objects if seen(o)) if c is not None]
    left = next((n for n in walk(kept) if unseen(n)), None)
    if left is not None:
        raise ValueError(f"{left.origin}: no_radiosity on a member of a CSG object other than a union is not "
                         "supported yet (on the whole object it is)")
    return RadiosityObjects(kept, kernels, hidden)

