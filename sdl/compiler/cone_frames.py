"""trace()'s normal on a cone or cylinder as POV-Ray computes it: through the cone's own frame.

POV-Ray keeps a cone as the unit cone of a frame of its own (a scale by the radius and length,
a rotation taking z onto the axis about ``<-axis.y, axis.x, 0>``, a translation: its
Compute_Coordinate_Transform) and finds a normal there, carried out through the frame's
inverse transpose.  The rotation's cos(90°) residue and its signed zeros reach the normal:
trace() on ``cylinder { -y, y, 1 }`` from -z gives ``<0, -6e-17, -1>``, which str() prints
"-0.000000".  povc's kernels compute the same normal in world space, exactly.  trace()
reports POV-Ray's reading instead (the kernel's hit gives the point and which part was met):
the frame with each transform statement of the cone and of what holds it composed in as
POV-Ray composes them (the nodes' ``steps``, each with POV-Ray's own matrices:
sdl/compiler/pov_transforms.py); of copies placed more than once, the one the point lies on.
"""
from __future__ import annotations

import math
import weakref

import numpy as np

from .leaf_paths import paths_to
from .pov_transforms import compose, identity, rows_of, transposed

# POV-Ray's EPSILON (a cone whose radii differ by less is a cylinder)
_EPSILON = 1e-10

# per cone or cylinder made by the scene: (base, apex, base radius, apex radius, its first transform)
_MADE: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()
# the same cones by leaf id, so that a hit on any other shape costs one look-up
_BY_LEAF: "weakref.WeakValueDictionary" = weakref.WeakValueDictionary()
# per traced object: leaf id -> (the object's transform then, the cone's POV-Ray frames along
# those paths), as scenes trace the same object thousands of times (tracevines)
_PLACEMENTS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def remember(node, first, second, first_radius, second_radius):
    """Keep what the scene wrote for a cone or cylinder (its first point and radius, then its
    second), as POV-Ray builds its frame from them: it reads the first point as the apex."""
    _MADE[node] = (tuple(map(float, second)), tuple(map(float, first)), float(second_radius),
                   float(first_radius), node.transform)
    _BY_LEAF[node.leaf_id] = node
    return node


def _unit(v):
    length = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    scale = 1.0 / length
    return [v[0] * scale, v[1] * scale, v[2] * scale]


def _coordinate_frame(origin, up, radius, length):
    """POV-Ray's Compute_Coordinate_Transform: (matrix, inverse), row vectors."""
    matrix, inverse = identity(), identity()
    for k, s in enumerate((radius, radius, length)):
        matrix[k][k], inverse[k][k] = s, 1.0 / s
    frame = (matrix, inverse)
    up = list(up)
    if abs(up[2]) > 1.0 - _EPSILON:
        about = [1.0, 0.0, 0.0]
        up[2] = -1.0 if up[2] < 0.0 else 1.0
    else:
        about = [-up[1], up[0], 0.0]
    v = _unit(about)
    c, s = math.cos(math.acos(up[2])), math.sin(math.acos(up[2]))
    rotation = identity()
    rotation[0][:3] = [v[0] * v[0] + c * (1.0 - v[0] * v[0]), v[0] * v[1] * (1.0 - c) + v[2] * s,
                       v[0] * v[2] * (1.0 - c) - v[1] * s]
    rotation[1][:3] = [v[0] * v[1] * (1.0 - c) - v[2] * s, v[1] * v[1] + c * (1.0 - v[1] * v[1]),
                       v[1] * v[2] * (1.0 - c) + v[0] * s]
    rotation[2][:3] = [v[0] * v[2] * (1.0 - c) + v[1] * s, v[1] * v[2] * (1.0 - c) - v[0] * s,
                       v[2] * v[2] + c * (1.0 - v[2] * v[2])]
    frame = compose(frame, (rotation, transposed(rotation)))
    move, back = identity(), identity()
    move[3][:3] = list(origin)
    back[3][:3] = [-origin[0], -origin[1], -origin[2]]
    return compose(frame, (move, back))


def _cone_frame(base, apex, base_radius, apex_radius):
    """(frame, whether it is a cylinder, the axis from base to apex, the base's z in the frame: its
    ``dist``) as POV-Ray's Compute_Cone_Data."""
    def cylinder(base, apex):
        axis = [apex[k] - base[k] for k in range(3)]
        length = math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
        scale = 1.0 / length
        axis = [a * scale for a in axis]
        return _coordinate_frame(base, axis, apex_radius, length), True, axis, 0.0

    if abs(apex_radius - base_radius) < _EPSILON:
        return cylinder(base, apex)
    axis = [apex[k] - base[k] for k in range(3)]
    length = math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
    scale = 1.0 / length
    axis = [a * scale for a in axis]
    if apex_radius < base_radius:            # the bigger end at the top
        base, apex = apex, base
        base_radius, apex_radius = apex_radius, base_radius
        axis = [a * -1.0 for a in axis]
    reach = base_radius * length / (apex_radius - base_radius)
    origin = [base[k] - axis[k] * reach for k in range(3)]
    total = reach + length
    if (apex_radius - base_radius) * length / total < _EPSILON:
        return cylinder(base, apex)
    return _coordinate_frame(origin, axis, apex_radius, total), False, axis, reach / total


def _placed_frame(cone, path):
    """POV-Ray's frame of ``cone`` placed along ``path``: its own frame with each transform
    statement composed in, the cone's own first, then those of what holds it, inner first;
    None where the statements do not account for where povc placed it."""
    base, apex, base_radius, apex_radius, first = _MADE[cone]
    frame, is_cylinder, _, dist = _cone_frame(base, apex, base_radius, apex_radius)
    world = cone.transform
    for holder in reversed(path[:-1]):
        world = world.then(holder.transform)
    placed = first
    for node in reversed(path):
        for step in node.steps:
            frame = compose(frame, rows_of(step))
            placed = placed.then(step)
    if not np.allclose(placed.matrix, world.matrix, rtol=1e-9, atol=1e-9):
        return None
    return frame, is_cylinder, dist, not cone.open


def _placements(root, leaf_id, cone) -> list:
    """POV-Ray's frames of ``cone`` at each of its places under ``root`` (``_placed_frame``),
    found once per object and again only when the object has been moved since."""
    kept = _PLACEMENTS.setdefault(root, {})
    found = kept.get(leaf_id)
    if found is None or found[0] is not root.transform or found[1] is not cone:
        frames = [placed for placed in (_placed_frame(cone, path) for path in paths_to(root, leaf_id)
                                        if path[-1] is cone) if placed is not None]
        found = kept[leaf_id] = (root.transform, cone, frames)
    return found[2]


def _local_point(inverse, point):
    return [point[0] * inverse[0][i] + point[1] * inverse[1][i] + point[2] * inverse[2][i]
            + inverse[3][i] for i in range(3)]


def _surface_miss(local, is_cylinder):
    """How far a point of the unit cone's (or cylinder's) frame lies from its side or caps."""
    radial = math.hypot(local[0], local[1])
    side = abs(radial - (1.0 if is_cylinder else abs(local[2])))
    cap = min(abs(local[2] - 1.0), abs(local[2]) if is_cylinder else abs(local[2] - 1.0))
    return min(side, cap)


# POV-Ray's Cone_Tolerance, and the nearest crossing its Find_Intersection keeps (MIN_ISECT_DEPTH)
_CONE_TOLERANCE = 1e-9
_MIN_ISECT_DEPTH = 1e-4


def _povray_part(inverse, is_cylinder, dist, closed, ray, t):
    """Which part POV-Ray's trace() meets along ``ray``: 'side', 'cap' (the apex's end) or 'base',
    by its Cone::Intersect in the frame and its Find_Intersection, which takes the crossings from
    the last found and keeps a later one only when strictly nearer (on an edge, the cap's); None
    where its nearest crossing is not the kernel's at ``t``."""
    origin, direction = ray
    p = _local_point(inverse, origin)
    d = [direction[0] * inverse[0][i] + direction[1] * inverse[1][i] + direction[2] * inverse[2][i]
         for i in range(3)]
    length = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    d = [x * (1.0 / length) for x in d]
    found = []

    def side(depth):
        z = p[2] + depth * d[2]
        if _CONE_TOLERANCE < depth < 1e7 and (0.0 if is_cylinder else dist) <= z <= 1.0:
            found.append((depth / length, "side"))

    if is_cylinder:
        a = d[0] * d[0] + d[1] * d[1]
        if a > _EPSILON:
            b, c = p[0] * d[0] + p[1] * d[1], p[0] * p[0] + p[1] * p[1] - 1.0
            disc = b * b - a * c
            if disc >= 0.0:
                disc = math.sqrt(disc)
                side((-b + disc) / a)
                side((-b - disc) / a)
    else:
        a = d[0] * d[0] + d[1] * d[1] - d[2] * d[2]
        b = d[0] * p[0] + d[1] * p[1] - d[2] * p[2]
        c = p[0] * p[0] + p[1] * p[1] - p[2] * p[2]
        if abs(a) < _EPSILON:
            if abs(b) > _EPSILON:
                side(-0.5 * c / b)
        else:
            disc = b * b - a * c
            if disc >= 0.0:
                disc = math.sqrt(disc)
                side((-b - disc) / a)
                side((-b + disc) / a)
    if closed and abs(d[2]) > _EPSILON:
        for plane, limit, part in ((1.0, 1.0, "cap"), (dist, 1.0 if is_cylinder else dist * dist, "base")):
            depth = (plane - p[2]) / d[2]
            x, y = p[0] + depth * d[0], p[1] + depth * d[1]
            if x * x + y * y <= limit and _CONE_TOLERANCE < depth < 1e7:
                found.append((depth / length, part))
    nearest, part = math.inf, None
    for depth, where in reversed(found):
        if depth < nearest and depth >= _MIN_ISECT_DEPTH:
            nearest, part = depth, where
    if part is None or t is None or abs(nearest - t) > 1e-7 * max(1.0, abs(t)):
        return None
    return part


def povray_normal(root, leaf_id, point, normal, ray=None, t=None):
    """The unit normal POV-Ray's trace() gives at ``point`` (world space) where the kernel's hit
    met the cone or cylinder ``leaf_id`` with ``normal`` at depth ``t`` along ``ray`` (origin, unit
    direction); ``normal`` itself for any other shape."""
    cone = _BY_LEAF.get(leaf_id)
    if cone is None:
        return normal
    placements = _placements(root, leaf_id, cone)
    if not placements:
        return normal
    # the copy the point lies on
    (frame, is_cylinder, dist, closed) = min(
        placements, key=lambda p: _surface_miss(_local_point(p[0][1], point), p[1]))
    inverse = frame[1]
    axis = _unit([inverse[0][2], inverse[1][2], inverse[2][2]])    # the frame's z, in world space
    along = float(np.dot(normal, axis))
    part = None if ray is None else _povray_part(inverse, is_cylinder, dist, closed, ray, t)
    if part is not None and part != "side":  # on an edge POV-Ray's arithmetic decides
        local = [0.0, 0.0, 1.0 if part == "cap" else -1.0]
    elif part is None and abs(along) > 1.0 - 1e-9:     # a cap: the apex's end, or the base's
        local = [0.0, 0.0, 1.0 if along > 0 else -1.0]
    else:
        local = _local_point(inverse, point)
        local[2] = 0.0 if is_cylinder else -local[2]
    world = [local[0] * inverse[i][0] + local[1] * inverse[i][1] + local[2] * inverse[i][2]
             for i in range(3)]
    return np.array(_unit(world))
