"""no_radiosity: objects radiosity's sample rays do not see (POV-Ray's NO_RADIOSITY_FLAG).

POV-Ray's sample rays, and the rays they spawn (mirrored, refracted: they keep the flag), pass
through an object marked ``no_radiosity`` as if it were not there; every other ray sees it, and
shadow rays (never radiosity rays, even from a sample ray's hit) are blocked by it.  A flag on an
object holds for everything in it.  Inside CSG, as POV-Ray's CSG tests its members' flags: a
union's and a merge's marked members are left out of their copies here, an intersection and a
difference trace every member whatever its flag (``sample_view``).

The sample rays find their hits in their own set of objects (``RadiosityObjects``: the compiled
rows and numpy nodes of the scene without the marked objects, the same nodes and texture ids),
chosen by ``integrator.closest_hit`` while radiosity samples.
"""
from __future__ import annotations

import copy

from .csg import Difference, Intersection, Merge, Union
from .flat import FlatPrimitives, split_flat
from .instance import Instance
from .node import walk
from .refusals import Unsupported
from .visibility import visible_to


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
    try:
        kept = [sample_view(o, False, False) for o in objects if not unseen(o)]
    except UnsupportedMember as e:
        raise Unsupported(NESTED_MEMBER, e.node.origin) from None
    return RadiosityObjects(kept, kernels, hidden)


NESTED_MEMBER = ("no_radiosity on an object in a union or merge that is itself inside an intersection, "
                 "difference or merge is not supported with radiosity yet")


class UnsupportedMember(Exception):
    """A marked object whose sample rays POV-Ray would take out of a union's or merge's hits but
    keep in the inside tests of a CSG around it: no tree of povc's objects traces that."""

    def __init__(self, node):
        super().__init__()
        self.node = node


def sample_view(node, marked_above: bool, inside_tested: bool):
    """``node`` as radiosity's sample rays see it (itself where nothing changes).  As POV-Ray's CSG
    traces them: a union and a merge pass over their marked members (the merge drops them from its
    inside tests too), an intersection or difference heeds no member's flag; a flag holds for
    everything inside its object (``marked_above``).  ``inside_tested``: whether a CSG around the
    node tests points for being inside it (then no member may be passed over)."""
    marked = marked_above or unseen(node)
    if type(node) is Instance:
        target = sample_view(node.target, marked, inside_tested)
        if target is node.target:
            return node
        out = copy.copy(node)
        out.target = target
        return out
    if isinstance(node, (Union, Merge)):
        kept = []
        for member in node.items:
            if marked or unseen(member):
                if inside_tested:
                    raise UnsupportedMember(member)
                continue
            kept.append(sample_view(member, False, inside_tested or isinstance(node, Merge)))
        return node.with_members(kept)
    if isinstance(node, (Intersection, Difference)):
        return node.with_members([sample_view(m, marked, True) for m in node.items])
    # a primitive, or a clipped or bounded object: nothing inside it may be passed over
    inner = [n for n in walk(node.children())]
    if any(unseen(n) or (marked and isinstance(n, (Union, Merge))) for n in inner):
        raise UnsupportedMember(node)
    return node


def refused_member(member, in_merge: bool):
    """The marked object in ``member`` (of an intersection, difference or merge: ``in_merge``)
    that ``sample_view`` cannot trace as POV-Ray does, or None."""
    if in_merge and unseen(member):
        return None         # passed over by the merge, inside tests included
    try:
        sample_view(member, False, True)
    except UnsupportedMember as e:
        return e.node
    return None
