"""A sphere of negative radius, drawn where POV-Ray 3.7 draws it.

POV-Ray keeps the radius as written.  The surface and the inside are those of
the sphere of radius |r| (both use r^2), but the bounding box, from
centre - r to centre + r, is turned inside out, and that box decides where
the sphere is seen (spheres.cpp, csg.cpp, parse.cpp):

* alone (bounded or clipped too), or in a union POV-Ray splits into its
  members (one at the top level, neither bounded nor clipped), the scene's
  bounding hierarchy never reaches it: nothing is drawn, and it casts no shadow;
* in an intersection or a difference the box of the whole comes out empty (or
  ignores a subtracted member), so POV-Ray keeps no box and draws the sphere
  of radius |r|;
* once a non-uniform scale, a ``matrix`` or a ``transform { }`` has been
  applied to it (or to an object holding it), POV-Ray treats it as an
  ellipsoid whose box is recomputed the right way out: drawn everywhere;
* in a merge, a union bounded or clipped, a union inside other CSG (not
  subtracted), a clipped_by or a bounded_by, its box is mixed into the others'
  and the sphere shows only through theirs: not reproduced, so refused by name.

The compiler builds the sphere of radius |r| and marks it
(:func:`mark_sphere`); :func:`place` settles each top-level object once it is
complete.  Transforms that make an ellipsoid are noted on the node they are
applied to (:func:`note_transform`), since a declared object is shared by its
placements.
"""
from __future__ import annotations

from tracer import Node, Transform
from tracer.clip import Bounded, Clipped
from tracer.csg import Difference, Intersection, Union
from tracer.instance import Instance
from tracer.shapes import Sphere
from tracer.transform import makes_ellipsoid

from ..errors import SceneError

# where a node stands, for the negative spheres in it
ALONE = "alone"         # linked into the scene's bounding hierarchy by its own box
IN_CSG = "csg"          # a member of an intersection or a difference (or below one)
SUBTRACTED = "subtracted"   # a subtracted member of a difference (POV-Ray ignores its box)
MIXED = "mixed"         # its box mixed into a merge's, an unsplit union's, a clip's or a bound's

_REFUSAL = ("a sphere of negative radius in a merge, in a union bounded or clipped or inside "
            "other CSG, or in clipped_by or bounded_by is not supported yet (POV-Ray shows it only "
            "through the box of the objects beside it)")


def mark_sphere(sphere: Sphere, radius_token) -> Sphere:
    """Mark ``sphere`` (built with the radius's absolute value) as written with a negative radius."""
    sphere.negative_radius_at = radius_token
    return sphere


def note_transform(node: Node, t: Transform) -> None:
    """Note on ``node`` that the negative spheres in it are ellipsoids for POV-Ray from now on."""
    if makes_ellipsoid(t):
        node.makes_ellipsoids = True


def place(node: Node, where: str = ALONE, ellipsoid: bool = False):
    """``node`` with its negative spheres as POV-Ray draws them ``where`` it stands: None when it is
    one that vanishes, a copy where a union it is in lost one, else ``node`` itself; raises
    SceneError at the radius of one POV-Ray would show only through other objects' boxes."""
    ellipsoid = ellipsoid or getattr(node, "makes_ellipsoids", False)
    if isinstance(node, Sphere):
        at = getattr(node, "negative_radius_at", None)
        if at is None or ellipsoid or where in (IN_CSG, SUBTRACTED):
            return node
        if where == ALONE:
            return None
        raise SceneError.at(at, _REFUSAL)
    if type(node) is Union and not node.inverse:
        # POV-Ray links a top-level union's members into the scene one by one; a subtracted one's
        # box is ignored; elsewhere the members' boxes are mixed into the union's
        inner = {ALONE: ALONE, SUBTRACTED: IN_CSG}.get(where, MIXED)
        kept = [placed for placed in (place(m, inner, ellipsoid) for m in node.items) if placed is not None]
        if len(kept) == len(node.items) and all(a is b for a, b in zip(kept, node.items)):
            return node
        copy = node.clone()
        copy.items = kept
        copy.forget_layout()
        return copy
    if isinstance(node, (Intersection, Difference)):
        for k, member in enumerate(node.items):
            place(member, SUBTRACTED if k and isinstance(node, Difference) else IN_CSG, ellipsoid)
        return node
    if isinstance(node, (Instance, Bounded, Clipped)):
        for solid in node.children()[1:]:       # clips and bounds mix their boxes into the object's
            place(solid, MIXED, ellipsoid)
        # a bounded or clipped union's box mixes its members' (a sphere's own box, inside out, has
        # the smaller volume and stays)
        alone = where == ALONE and isinstance(node, (Bounded, Clipped)) and not isinstance(node.target, Sphere)
        target = place(node.target, MIXED if alone else where, ellipsoid)
        if target is None:
            return None
        if target is not node.target:
            node = node.clone()
            node.target = target
        return node
    for child in node.children():               # a merge, and anything else holding objects
        place(child, MIXED, ellipsoid)
    return node
