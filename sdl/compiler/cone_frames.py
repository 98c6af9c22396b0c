"""trace()'s normal on a cone or cylinder as POV-Ray computes it: through the cone's own frame.

POV-Ray keeps a cone as the unit cone of a frame of its own (a scale by the radius and length,
a rotation taking z onto the axis about ``<-axis.y, axis.x, 0>``, a translation: its
Compute_Coordinate_Transform) and finds a normal there, carried out through the frame's
inverse transpose.  The rotation's cos(90°) residue and its signed zeros reach the normal:
trace() on ``cylinder { -y, y, 1 }`` from -z gives ``<0, -6e-17, -1>``, which str() prints
"-0.000000".  povc's kernels compute the same normal in world space, exactly.  For a cone or
cylinder moved since it was made by translations alone (its own or those of what holds it),
trace() reports POV-Ray's reading (the kernel's hit gives the point and which part was met);
one rotated or scaled keeps the kernel's normal, equal to POV-Ray's but for the sign of zeros.
"""
from __future__ import annotations

import math
import weakref

import numpy as np

# POV-Ray's EPSILON (a cone whose radii differ by less is a cylinder)
_EPSILON = 1e-10

# per cone or cylinder made by the scene: (base, apex, base radius, apex radius, its first transform)
_MADE: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()
# the same cones by leaf id, so that a hit on any other shape costs one look-up
_BY_LEAF: "weakref.WeakValueDictionary" = weakref.WeakValueDictionary()
# per traced object: leaf id -> the nodes from the object down to that cone (found once)
_PATHS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def remember(node, first, second, first_radius, second_radius):
    """Keep what the scene wrote for a cone or cylinder (its first point and radius, then its
    second), as POV-Ray builds its frame from them: it reads the first point as the apex."""
    _MADE[node] = (tuple(map(float, second)), tuple(map(float, first)), float(second_radius),
                   float(first_radius), node.transform)
    _BY_LEAF[node.leaf_id] = node
    return node


def _identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def _times(a, b):
    """The 4x4 product a * b, each element summed in POV-Ray's order."""
    return [[a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j]
             for j in range(4)] for i in range(4)]


def _compose(frame, matrix, inverse):
    """POV-Ray's Compose_Transforms: the matrix after, the inverse before."""
    return _times(frame[0], matrix), _times(inverse, frame[1])


def _unit(v):
    length = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    scale = 1.0 / length
    return [v[0] * scale, v[1] * scale, v[2] * scale]


def _coordinate_frame(origin, up, radius, length):
    """POV-Ray's Compute_Coordinate_Transform: (matrix, inverse), row vectors."""
    matrix, inverse = _identity(), _identity()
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
    rotation = _identity()
    rotation[0][:3] = [v[0] * v[0] + c * (1.0 - v[0] * v[0]), v[0] * v[1] * (1.0 - c) + v[2] * s,
                       v[0] * v[2] * (1.0 - c) - v[1] * s]
    rotation[1][:3] = [v[0] * v[1] * (1.0 - c) - v[2] * s, v[1] * v[1] + c * (1.0 - v[1] * v[1]),
                       v[1] * v[2] * (1.0 - c) + v[0] * s]
    rotation[2][:3] = [v[0] * v[2] * (1.0 - c) + v[1] * s, v[1] * v[2] * (1.0 - c) - v[0] * s,
                       v[2] * v[2] + c * (1.0 - v[2] * v[2])]
    frame = _compose(frame, rotation, [list(row) for row in zip(*rotation)])
    move, back = _identity(), _identity()
    move[3][:3] = list(origin)
    back[3][:3] = [-origin[0], -origin[1], -origin[2]]
    return _compose(frame, move, back)


def _cone_frame(base, apex, base_radius, apex_radius):
    """(frame, whether it is a cylinder, the axis from base to apex) as POV-Ray's Compute_Cone_Data."""
    def cylinder(base, apex):
        axis = [apex[k] - base[k] for k in range(3)]
        length = math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
        scale = 1.0 / length
        axis = [a * scale for a in axis]
        return _coordinate_frame(base, axis, apex_radius, length), True, axis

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
    return _coordinate_frame(origin, axis, apex_radius, total), False, axis


def _path(root, leaf_id) -> list:
    """The nodes from ``root`` down to the node with this leaf id ([] if none, or if it is
    placed more than once under ``root``, as copies of one declared object are: the hit
    does not say which)."""
    paths = _PATHS.setdefault(root, {})
    if leaf_id not in paths:
        found, stack = [], [(root, (root,))]
        while stack:
            node, path = stack.pop()
            if node.leaf_id == leaf_id:
                found.append(list(path))
            stack.extend((child, path + (child,)) for child in node.children())
        paths[leaf_id] = found[0] if len(found) == 1 else []
    return paths[leaf_id]


def _translated_cone(root, leaf_id):
    """(the cone or cylinder with this leaf id under ``root``, the translation it was moved by
    since it was made, itself or by what holds it) where nothing else moved it; else None."""
    cone = _BY_LEAF.get(leaf_id)
    path = _path(root, leaf_id) if cone is not None else []
    if not path or path[-1] is not cone:
        return None
    world = cone.transform
    for holder in reversed(path[:-1]):
        world = world.then(holder.transform)
    first = _MADE[cone][4]
    if not (np.array_equal(world.matrix[:3, :3], first.matrix[:3, :3])
            and np.array_equal(world.inverse[:3, :3], first.inverse[:3, :3])):
        return None
    return cone, [float(v) for v in world.matrix[:3, 3] - first.matrix[:3, 3]]


def povray_normal(root, leaf_id, point, normal):
    """The unit normal POV-Ray's trace() gives at ``point`` (world space) where the kernel's hit
    met the cone or cylinder ``leaf_id`` with ``normal``; ``normal`` itself for any other shape."""
    found = _translated_cone(root, leaf_id)
    if found is None:
        return normal
    node, moved = found
    base, apex, base_radius, apex_radius, _ = _MADE[node]
    frame, is_cylinder, axis = _cone_frame(base, apex, base_radius, apex_radius)
    if any(moved):                       # POV-Ray composes each translate into the frame
        move, back = _identity(), _identity()
        move[3][:3] = moved
        back[3][:3] = [-v for v in moved]
        frame = _compose(frame, move, back)
    inverse = frame[1]
    along = float(np.dot(normal, axis))
    if abs(along) > 1.0 - 1e-9:              # a cap: the apex's end, or the base's
        local = [0.0, 0.0, 1.0 if along > 0 else -1.0]
    else:
        local = [point[0] * inverse[0][i] + point[1] * inverse[1][i] + point[2] * inverse[2][i]
                 + inverse[3][i] for i in range(3)]
        local[2] = 0.0 if is_cylinder else -local[2]
    world = [local[0] * inverse[i][0] + local[1] * inverse[i][1] + local[2] * inverse[i][2]
             for i in range(3)]
    return np.array(_unit(world))
