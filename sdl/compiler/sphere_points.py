"""trace()'s point and normal on a sphere as POV-Ray computes them, rounding and signed zeros included.

POV-Ray keeps a sphere as a centre and radius while it is only moved, turned or scaled alike
(the centre goes through each statement); the first other statement (a ``matrix``, a
``transform { }``, an uneven scale) makes it an ellipsoid with a transform of its own that every
later statement composes into.  An ellipsoid's crossing is found in its own space (the ray's
origin and direction through the inverse, the direction normalised there) and the point carried
back out, so a point povc computes in world space as exactly ``0`` can be POV-Ray's ``-1e-17``,
which str() prints "-0.000000".  trace() reports POV-Ray's reading: the kernel's hit says which
sphere was met, this module repeats POV-Ray's arithmetic for it (its Sphere::Intersect and
Normal, its matrix products: sdl/compiler/pov_transforms.py).
"""
from __future__ import annotations

import math
import weakref

import numpy as np

from tracer import Transform
from tracer.shapes import Sphere
from tracer.transform import makes_ellipsoid

from .leaf_paths import paths_to
from .pov_transforms import compose, identity, rows_of, rotation_rows, scaling_rows, translation_rows

# POV-Ray's sphere ignores crossings nearer than this (its DEPTH_TOLERANCE) and its EPSILON
_DEPTH_TOLERANCE = 1e-6
_EPSILON = 1e-10

# what povray_sphere_hit answers where POV-Ray's arithmetic misses the sphere the kernel grazed and
# the traced object is that sphere alone (POV-Ray's trace() finds nothing: <0, 0, 0>)
MISS = "miss"

# per traced object: leaf id -> (the object's transform then, the sphere's placement or None,
# whether the object is that sphere alone),
# as scenes trace the same object thousands of times
_PLACED: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _through(rows, p, moved=True):
    """MTransPoint (``moved``) or MInvTransDirection-style product of a point with 4x4 rows."""
    return [p[0] * rows[0][i] + p[1] * rows[1][i] + p[2] * rows[2][i] + (rows[3][i] if moved else 0.0)
            for i in range(3)]


def _normal_through(inverse, n):
    """MTransNormal: the inverse's transpose."""
    return [n[0] * inverse[i][0] + n[1] * inverse[i][1] + n[2] * inverse[i][2] for i in range(3)]


def _scaled(v, k):
    """VInverseScale: each component times the reciprocal."""
    r = 1.0 / k
    return [v[0] * r, v[1] * r, v[2] * r]


def _length(v):
    return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def _depths(origin, direction, centre, radius2):
    """POV-Ray's Sphere::Intersect: the two depths along a unit direction, or None."""
    oc = [centre[k] - origin[k] for k in range(3)]
    oc2 = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2]
    closest = oc[0] * direction[0] + oc[1] * direction[1] + oc[2] * direction[2]
    if oc2 >= radius2 and closest < _EPSILON:
        return None
    half2 = radius2 - oc2 + closest * closest
    if half2 > _EPSILON:
        half = math.sqrt(half2)
        return closest - half, closest + half
    return None


def _depth_near(origin, direction, centre, radius2, t, scale=1.0):
    """The depth of POV-Ray's crossing that the kernel's hit at world depth ``t`` is (a CSG shows
    either crossing of its sphere), the depth being ``scale`` times the world one; or None."""
    depths = _depths(origin, direction, centre, radius2)
    if depths is None:
        return None
    near = [depth for depth in depths if _DEPTH_TOLERANCE < depth < 1e7
            and abs(depth / scale - t) <= 1e-6 * max(1.0, abs(t))]
    return near[0] if near else None


def _steps_kind(step):
    """'move', 'turn', 'scale' (statements the compiler built), 'other' (a sphere-keeping transform
    made otherwise) or None for a statement that makes an ellipsoid."""
    if makes_ellipsoid(step):
        return None
    build = getattr(step, "source", (None,))[0]
    return {translation_rows: "move", rotation_rows: "turn", scaling_rows: "scale"}.get(build, "other")


def _placed(sphere, path):
    """(centre, radius, ellipsoid rows or None) of ``sphere`` placed along ``path`` as POV-Ray
    holds it; None where the statements do not account for where povc placed it."""
    centre, radius = [float(c) for c in sphere.center], float(sphere.radius)
    world = sphere.transform
    for holder in reversed(path[:-1]):
        world = world.then(holder.transform)
    placed = Transform.scale(radius).then(Transform.translate(sphere.center))
    trans = None
    for node in reversed(path):
        for step in node.steps:
            placed = placed.then(step)
            kind = None if trans is not None else _steps_kind(step)
            if kind is None:
                trans = compose(trans if trans is not None else (identity(), identity()), rows_of(step))
            elif kind == "move":
                v = rows_of(step)[0][3]
                centre = [centre[k] + v[k] for k in range(3)]
            elif kind == "scale":
                s = rows_of(step)[0][0][0]
                centre, radius = [c * s for c in centre], radius * abs(s)
            elif kind == "turn":
                centre = _through(rows_of(step)[0], centre)
            else:                   # a move, turn or even scale made otherwise: its matrix
                centre = _through(rows_of(step)[0], centre)
                radius *= math.sqrt(float(step.matrix[:3, 0] @ step.matrix[:3, 0]))
    if not np.allclose(placed.matrix, world.matrix, rtol=1e-9, atol=1e-9):
        return None
    return centre, radius, trans


def _placement(root, leaf_id):
    """``_placed`` of the sphere ``leaf_id`` under ``root`` (None for another shape, or a sphere
    placed more than once), found once per object and again only when it has been moved since."""
    kept = _PLACED.setdefault(root, {})
    found = kept.get(leaf_id)
    if found is None or found[0] is not root.transform:
        paths = paths_to(root, leaf_id)
        sphere = paths[0][-1] if len(paths) == 1 else None
        placed = None
        if isinstance(sphere, Sphere) and sphere.radius > 0:
            placed = _placed(sphere, paths[0])
        found = kept[leaf_id] = (root.transform, placed, _leaves(root) == 1)
    return found[1], found[2]


def _leaves(root) -> int:
    """How many shapes are under ``root`` (nodes without children)."""
    count, stack = 0, [root]
    while stack:
        children = stack.pop().children()
        count += not children
        stack.extend(children)
    return count


def povray_sphere_hit(root, leaf_id, origin, direction, t):
    """(point, unit normal) that POV-Ray's trace() gives from ``origin`` along the unit
    ``direction`` where the kernel's hit met the sphere ``leaf_id`` at depth ``t``; None for any
    other shape (or a sphere placed more than once, or one POV-Ray's arithmetic does not cross
    there while the object holds more); MISS where it does not and the object is that sphere."""
    placed, alone = _placement(root, leaf_id)
    if placed is None:
        return None
    centre, radius, trans = placed
    miss = MISS if alone else None
    o, d = [float(x) for x in origin], [float(x) for x in direction]
    if trans is None:
        depth = _depth_near(o, d, centre, radius * radius, t)
        if depth is None:
            return miss
        point = [o[k] + depth * d[k] for k in range(3)]
        normal = _scaled([point[k] - centre[k] for k in range(3)], radius)
        return np.array(point), np.array(normal)
    matrix, inverse = trans
    local_o, local_d = _through(inverse, o), _through(inverse, d, moved=False)
    length = _length(local_d)
    local_d = _scaled(local_d, length)
    depth = _depth_near(local_o, local_d, centre, radius * radius, t, length)
    if depth is None:
        return miss
    point = _through(matrix, [local_o[k] + depth * local_d[k] for k in range(3)])
    back = _through(inverse, point)
    normal = _normal_through(inverse, [back[k] - centre[k] for k in range(3)])
    return np.array(point), np.array(_scaled(normal, _length(normal)))
