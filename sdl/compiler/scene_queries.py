"""Questions a scene asks of its declared objects while it is read: ``trace()`` and ``inside()``.

POV-Ray answers them at parse time with its own intersection and inside tests;
povc asks the tracer's model of the object, so no shape is written twice: the
first crossing from the compiled kernels where the object flattens into their
rows (``tracer/flat.py``), else from the numpy path (``Node.hit``); inside from
``Node.intervals``.  What a declared object needs beyond the node itself (its
flattened rows, which of its shapes are inverted) is made once per object and
kept while the object lives, as scenes call trace() thousands of times.
"""
from __future__ import annotations

import math
import weakref

import numpy as np

from tracer import compiled
from tracer.inside import inside as inside_of
from tracer.shape_inside import own_inside
from tracer.flat import FlatPrimitives, split_flat
from tracer.csg import Difference
from tracer.shapes import Disc
from tracer.shapes.mesh import Mesh

from .cone_frames import povray_normal
from .sphere_points import MISS, povray_sphere_hit

# POV-Ray's shapes ignore intersections nearer than this to a ray's origin (DEPTH_TOLERANCE).
TRACE_MIN_DISTANCE = 1e-6

# inside() follows one ray through the point: a direction on no axis and in no
# diagonal plane, so that it meets the edges and corners of boxes and meshes only by chance.
_PROBE_DIRECTION = np.array([[0.5773, 0.4913, 0.6522]]) / np.linalg.norm([0.5773, 0.4913, 0.6522])

# per declared object: leaf id -> -1 where the shape is inverted (its normal flipped), else 1
_LEAF_SIGNS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _leaf_signs(node) -> dict:
    """Whether each shape under ``node`` is inverted as POV-Ray inverts it: by ``inverse``
    (on it or on a CSG above it) and by being subtracted in a ``difference``."""
    signs = _LEAF_SIGNS.get(node)
    if signs is None:
        signs = {}
        stack = [(node, False)]
        while stack:
            current, inverted = stack.pop()
            inverted ^= bool(current.inverse)
            signs.setdefault(current.leaf_id, -1 if inverted else 1)
            for k, member in enumerate(current.children()):
                stack.append((member, inverted ^ (isinstance(current, Difference) and k > 0)))
        _LEAF_SIGNS[node] = signs
    return signs


# per declared object: (the transform it had, its FlatPrimitives or None for the numpy path)
_PREPARED: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _first_hit(node, o, d):
    """(t, normal, leaf) of the object's first crossing of the rays (world space), from the
    compiled rows when the whole object flattens into them.  A node moved since it was prepared
    is prepared again."""
    prepared = _PREPARED.get(node)
    if prepared is None or prepared[0] is not node.transform:
        flat, kernels = None, compiled.load()
        if kernels is not None:
            rows, rest = split_flat([node])
            if rows and not rest:
                flat = FlatPrimitives(rows, kernels)
        prepared = _PREPARED[node] = (node.transform, flat)
    flat = prepared[1]
    if flat is None:
        hit = node.hit(o, d, TRACE_MIN_DISTANCE, np.inf)
        return hit.t, hit.normal, hit.leaf
    return flat.crossing(o, d, _NEAREST_ALLOWED, _FARTHEST)


# one ray's (tmin, tmax) for the compiled rows
_NEAREST_ALLOWED = np.full(1, TRACE_MIN_DISTANCE)
_FARTHEST = np.full(1, np.inf)


def _members(node):
    """The node and every node under it."""
    stack = [node]
    while stack:
        current = stack.pop()
        yield current
        stack.extend(current.children())


def trace(node, origin, direction):
    """``trace(OBJECT, START, DIRECTION)``: (the first point where the ray meets the object, the
    object's unit normal there), world space; both ``<0,0,0>`` on a miss or a zero direction.

    As in POV-Ray the direction is normalised and the normal is the shape's own geometric
    normal (no normal { } perturbation), flipped for an inverted shape.
    """
    o = np.asarray(origin, float).reshape(1, 3)
    d = np.asarray(direction, float).reshape(1, 3)
    length = float(np.linalg.norm(d))
    zero = np.zeros(3)
    if not length > 0:
        return zero, zero
    d = d * (1.0 / length)                  # POV-Ray's VNormalizeEq
    t, normals, leaves = _first_hit(node, o, d)
    t = float(t[0])
    if not math.isfinite(t):
        return zero, zero
    normal = normals[0].astype(float)
    size = float(np.linalg.norm(normal))
    if size > 0:
        normal = normal / size
    point = o[0] + t * d[0]
    leaf = int(leaves[0])
    sphere = povray_sphere_hit(node, leaf, o[0], d[0], t)    # a sphere's, by POV-Ray's arithmetic
    if sphere is MISS:                          # a grazing ray POV-Ray's sphere test does not count
        return zero, zero
    if sphere is not None:
        point, normal = sphere
    normal = povray_normal(node, leaf, point, normal, (o[0], d[0]), t)    # a cone's, through its frame
    normal = normal * _leaf_signs(node).get(leaf, 1)
    return point, normal


def inside(node, point) -> bool:
    """``inside(OBJECT, POINT)``: whether the point lies inside the solid (world space).

    As POV-Ray's Inside_Object: CSG from its members' insides, each shape by its own test
    where POV-Ray's is not the parity of a line's crossings (``tracer/shape_inside.py``),
    else by that parity (along the mesh's inside_vector for a mesh, as POV-Ray counts it).
    As in POV-Ray a triangle or a mesh without inside_vector (a patch) has no inside to ask about.
    """
    members = list(_members(node))
    if any(isinstance(member, Mesh) and member.inside is None for member in members):
        # POV-Ray's patch objects, and CSG holding one: "Solid object identifier expected."
        raise ValueError("inside() needs a solid object: a triangle, or a mesh without inside_vector, "
                         "has no inside")
    if any(isinstance(member, Disc) for member in members):
        # POV-Ray's disc has an inside of its own (the half-space behind it); povc's disc has none
        raise ValueError("inside() of an object with a disc is not supported yet")
    p = np.asarray(point, float).reshape(1, 3)
    meshes = [member for member in members if isinstance(member, Mesh)]
    # POV-Ray counts a mesh's crossings along its inside_vector, a direction in world space
    direction = _PROBE_DIRECTION if not meshes else meshes[0].inside.reshape(1, 3)
    return bool(inside_of(node, p, direction, own_inside)[0])
