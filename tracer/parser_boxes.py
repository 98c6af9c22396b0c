"""Each object's box as POV-Ray 3.7's parser keeps it, for ``min_extent()`` and ``max_extent()``.

POV-Ray stores a box as a lower corner and lengths in single precision, computes it per shape
from the shape's own description and moves it through transforms by its eight corners (so a
rotated cylinder's box is looser than povc's).  Spheres stay exact while moved, turned and
uniformly scaled; CSG, meshes and blobs move the box they have step by step, one transform
statement at a time; a bound or clip's box replaces an object's where it is smaller.  The
tracer's own boxes (``Node.bounds``) stay tight: only the extents read these.
"""
from __future__ import annotations

import math

import numpy as np

from .clip import Bounded, Clipped
from .csg import CSG, Difference, EmptySolid, Intersection, half_space_box
from .instance import Instance
from .light_group import LightGroup
from .node import Node
from .shapes.bicubic_patch import BicubicPatch
from .shapes.blob import CYLINDER_COMPONENT, Blob, BASE_CAP, APEX_CAP
from .shapes.cone import Cone
from .shapes.disc import Disc
from .shapes.height_field import HeightField
from .shapes.mesh import Mesh, SinglePrecisionMesh
from .shapes.ovus import Ovus
from .shapes.plane import Plane
from .shapes.polygon import Polygon
from .shapes.quadric import Quadric
from .shapes.sphere import Sphere
from .shapes.text import Glyph
from .transform import IDENTITY, Transform, makes_ellipsoid

BOUND_HUGE = 2.0e10         # POV-Ray's; an unbounded object's box is -BOUND_HUGE/2 .. +BOUND_HUGE/2
CRITICAL_LENGTH = 1.0e6     # a CSG box longer than this is taken as unbounded
EPSILON = 1e-10             # POV-Ray's EPSILON
SMALL_TOLERANCE = 1e-3      # POV-Ray's SMALL_TOLERANCE (a disc's thickness, a flat polygon's)

_F32 = np.float32


class ParserBox:
    """A lower corner and lengths, each held in single precision as POV-Ray's BBox is."""

    __slots__ = ("lower", "lengths")

    def __init__(self, lower, lengths):
        self.lower = np.asarray(lower, np.float64).astype(_F32)
        self.lengths = np.asarray(lengths, np.float64).astype(_F32)

    @classmethod
    def from_min_max(cls, mins, maxs) -> "ParserBox":
        mins, maxs = np.asarray(mins, np.float64), np.asarray(maxs, np.float64)
        return cls(mins, maxs - mins)

    @classmethod
    def unbounded(cls) -> "ParserBox":
        return cls(np.full(3, -BOUND_HUGE / 2), np.full(3, BOUND_HUGE))

    def min_max(self):
        """(mins, maxs) in double precision, the upper corner summed in double (Make_min_max_from_BBox)."""
        mins = self.lower.astype(np.float64)
        return mins, mins + self.lengths.astype(np.float64)

    def minimum(self) -> np.ndarray:
        return self.lower.astype(np.float64)

    def maximum(self) -> np.ndarray:
        """The upper corner as min_extent's sibling reads it: summed in single precision."""
        return (self.lower + self.lengths).astype(np.float64)

    def volume(self) -> float:
        lengths = self.lengths.astype(np.float64)
        return float(lengths[0] * lengths[1] * lengths[2])

    def moved(self, t: Transform) -> "ParserBox":
        """The box of the eight corners carried by ``t`` (Recompute_BBox), clipped at BOUND_HUGE/2."""
        if t is IDENTITY:
            return self
        mins, maxs = self.min_max()
        corners = np.array([[(maxs if i & 1 else mins)[0], (maxs if i & 2 else mins)[1],
                             (maxs if i & 4 else mins)[2]] for i in range(1, 9)])
        placed = _points_through(corners, t.matrix)
        lo = np.maximum(np.minimum(placed.min(axis=0), BOUND_HUGE), -BOUND_HUGE / 2)
        hi = np.minimum(np.maximum(placed.max(axis=0), -BOUND_HUGE), BOUND_HUGE / 2)
        return ParserBox.from_min_max(lo, hi)


def _points_through(points, m):
    """Points (n, 3) through the 4x4 matrix ``m``, summed in POV-Ray's order (MTransPoint)."""
    p = np.asarray(points, np.float64)
    return np.stack([p[:, 0] * m[r, 0] + p[:, 1] * m[r, 1] + p[:, 2] * m[r, 2] + m[r, 3] for r in range(3)],
                    axis=1)


def _composed(steps) -> Transform:
    out = IDENTITY
    for step in steps:
        out = out.then(step)
    return out


def _own_frame(node: Node) -> np.ndarray:
    """The matrix the shape set up itself before any transform statement (its transform without
    the recorded steps)."""
    return _composed(node.steps).inverse @ node.transform.matrix


def _box_of_points(points, pad=0.0) -> ParserBox:
    p = np.asarray(points, np.float64)
    return ParserBox.from_min_max(p.min(axis=0) - pad, p.max(axis=0) + pad)


def coordinate_frame(origin, up, radius, length) -> np.ndarray:
    """POV-Ray's Compute_Coordinate_Transform as a 4x4 (column vectors): scale <radius, radius,
    length>, turn z onto ``up`` about z x up, move to ``origin``."""
    up = np.asarray(up, np.float64).copy()
    if abs(up[2]) > 1.0 - EPSILON:
        about = np.array([1.0, 0.0, 0.0])
        up[2] = -1.0 if up[2] < 0.0 else 1.0
    else:
        about = np.array([-up[1], up[0], 0.0])
    v = about / math.sqrt(float(about @ about))
    angle = math.acos(up[2])
    c, s = math.cos(angle), math.sin(angle)
    cross = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    turn = np.eye(4)         # Rodrigues' rotation by the angle about v
    turn[:3, :3] = c * np.eye(3) + s * cross + (1.0 - c) * np.outer(v, v)
    scale = np.diag([radius, radius, length, 1.0])
    move = np.eye(4)
    move[:3, 3] = origin
    return move @ turn @ scale


def parser_box(node: Node, after=()) -> ParserBox:
    """``node``'s box as POV-Ray's parser has it, in its parent's space, after the transforms
    ``after`` (those of the ``object { }`` statements that placed a copy of it)."""
    for kind, rule in _RULES:
        if isinstance(node, kind):
            return rule(node, tuple(after))
    return _whole(node, tuple(after))


def _whole(node, after) -> ParserBox:
    """The shape's own box through its whole transform (most shapes: Compute_BBox with Trans); a
    shape whose tracer box is padded says its unpadded one (``parser_local_box``)."""
    local = node.parser_local_box() if hasattr(node, "parser_local_box") else node.local_bounds()
    if local is None:
        return ParserBox.unbounded()
    lo, hi = (np.asarray(v, np.float64) for v in local)
    return ParserBox(lo, hi - lo).moved(node.transform.then(_composed(after)))


def _stepwise(box: ParserBox, node, after) -> ParserBox:
    for step in node.steps + after:
        box = box.moved(step)
    return box


def _instance(node: Instance, after) -> ParserBox:
    return parser_box(node.target, node.steps + after)


def _sphere(node: Sphere, after) -> ParserBox:
    """Moved, turned or scaled alike, a sphere keeps its centre and radius (a negative one as
    written); the first other transform makes it an ellipsoid whose box follows every later one."""
    radius = -node.radius if getattr(node, "negative_radius_at", None) is not None else node.radius
    return _round_box(node.center.copy(), radius, node.steps + after)


def _empty(node: EmptySolid, after) -> ParserBox:
    """A sphere of radius 0: its centre."""
    return _round_box(node.point.copy(), 0.0, node.steps + after)


def _round_box(centre, radius, steps) -> ParserBox:
    for k, step in enumerate(steps):
        if makes_ellipsoid(step):
            return ParserBox(centre - radius, np.full(3, 2.0 * radius)).moved(_composed(steps[k:]))
        centre = _points_through(centre[None], step.matrix)[0]
        radius *= math.sqrt(float(step.matrix[:3, 0] @ step.matrix[:3, 0]))
    return ParserBox(centre - radius, np.full(3, 2.0 * radius))


def _cone(node: Cone, after) -> ParserBox:
    """POV-Ray's unit cone or cylinder box ([-1, 1]^2 x [dist, 1]) through its own axis frame.
    POV-Ray names the first point written the apex and the second the base, and turns a cone
    so that its wider end is the apex."""
    frame = _own_frame(node)
    length = node.length
    first, up = frame[:3, 3], frame[:3, 2] / math.sqrt(float(frame[:3, 2] @ frame[:3, 2]))
    base, axis, r_apex, r_base = first + up * length, -up, node.r0, node.r1   # the axis runs to the apex
    dist = 0.0
    own = None
    if abs(r_apex - r_base) >= EPSILON:
        if r_apex < r_base:
            base, axis, r_apex, r_base = first, up, r_base, r_apex
        before = r_base * length / (r_apex - r_base)
        total = before + length
        if (r_apex - r_base) * length / total >= EPSILON:
            dist = before / total
            own = coordinate_frame(base - axis * before, axis, r_apex, total)
    if own is None:             # a cylinder
        own = coordinate_frame(base, axis, r_apex, length)
    placement = Transform(own).then(_composed(node.steps + after))
    return ParserBox(np.array([-1.0, -1.0, dist]), np.array([2.0, 2.0, 1.0 - dist])).moved(placement)


def _disc(node: Disc, after) -> ParserBox:
    frame = _own_frame(node)
    axis = frame[:3, 2] / math.sqrt(float(frame[:3, 2] @ frame[:3, 2]))
    own = coordinate_frame(frame[:3, 3], axis, 1.0, 1.0)
    r = node.radius
    box = ParserBox(np.array([-r, -r, -SMALL_TOLERANCE]), np.array([2 * r, 2 * r, 2 * SMALL_TOLERANCE]))
    return box.moved(Transform(own).then(_composed(node.steps + after)))


def _blob(node: Blob, after) -> ParserBox:
    """The box of the components' bounding spheres (those of positive strength), moved step by step."""
    mins, maxs = np.full(3, BOUND_HUGE), np.full(3, -BOUND_HUGE)
    for component in node.components:
        if component.strength <= 0:
            continue
        for kind, _ in component.elements():
            centre, radius = _element_sphere(component, kind)
            mins, maxs = np.minimum(mins, centre - radius), np.maximum(maxs, centre + radius)
    return _stepwise(ParserBox.from_min_max(mins, maxs), node, after)


def _element_sphere(component, kind):
    """A blob element's bounding sphere (centre, radius) in blob space, as POV-Ray widens it by
    the element's transform (the longest side of a cube of the radius carried by it)."""
    r2 = component.radius2
    if component.matrix is None:
        return component.centre, math.sqrt(r2)
    if component.kind == CYLINDER_COMPONENT:
        created = component.created_frame
        up = created[:3, 2] / math.sqrt(float(created[:3, 2] @ created[:3, 2]))
        own = coordinate_frame(created[:3, 3], up, 1.0, 1.0)
        trans = component.matrix @ np.linalg.inv(created) @ own
        centre = {BASE_CAP: 0.0, APEX_CAP: component.length}.get(kind, 0.5 * component.length)
        centre = np.array([0.0, 0.0, centre])
        if kind == CYLINDER_COMPONENT:
            r2 = r2 + (0.5 * component.length) ** 2
    else:
        trans, centre = component.matrix, component.centre
    r = math.sqrt(r2)
    centre = _points_through(centre[None], trans)[0]
    cube = ParserBox(np.zeros(3), np.full(3, r)).moved(Transform(trans))
    r = float(np.max(np.abs(cube.lengths.astype(np.float64))))
    return centre, math.sqrt(r * r + EPSILON)


def _mesh(node: Mesh, after) -> ParserBox:
    """mesh and mesh2: their vertices' box, moved step by step; a lone triangle: its moved
    corners' box, EPSILON wider; a bicubic patch: its moved control points' box."""
    if isinstance(node, BicubicPatch):
        points = _points_through(node.points.reshape(-1, 3), node.transform.then(_composed(after)).matrix)
        return _box_of_points(points)
    if isinstance(node, SinglePrecisionMesh):
        return _stepwise(_box_of_points(node.vertices), node, after)
    corners = _points_through(node.vertices, node.transform.then(_composed(after)).matrix)
    return _box_of_points(corners, EPSILON)


def _ovus(node: Ovus, after) -> ParserBox:
    """The widest of the radii and the connecting circle's reach, bottom to top, through its transform."""
    widest = max(node.tube - node.tube_x, node.bottom, node.top)
    box = ParserBox(np.array([-widest, -node.bottom, -widest]),
                    np.array([2 * widest, 2 * node.bottom + node.top, 2 * widest]))
    return box.moved(node.transform.then(_composed(after)))


def _polygon(node: Polygon, after) -> ParserBox:
    """The moved points' box, SMALL_TOLERANCE wider on each side along an axis it is flat in."""
    box = _box_of_points(_points_through(node.points, _composed(node.steps + after).matrix))
    flat = np.abs(box.lengths) < SMALL_TOLERANCE
    box.lower = np.where(flat, box.lower - _F32(SMALL_TOLERANCE), box.lower).astype(_F32)
    box.lengths = np.where(flat, box.lengths + _F32(2 * SMALL_TOLERANCE), box.lengths).astype(_F32)
    return box


def _quadric(node: Quadric, after) -> ParserBox:
    """A quadric's box from its form (Compute_BBox at its creation: no range), moved step by step."""
    return _stepwise(quadric_form_box(node.q, ParserBox.unbounded()), node, after)


def quadric_form_box(q, old: ParserBox, clip_min=None, clip_max=None) -> ParserBox:
    """POV-Ray's box of the quadric ``q`` (the symmetric 4x4 form, coefficients as they are now)
    within the range ``clip_min``..``clip_max`` (None: unlimited), kept only where its volume is
    below ``old``'s: a quadric with mixed terms gets the range itself; an ellipsoid or an
    elliptic cylinder along an axis its exact extent, centred where the linear terms move it;
    cones, hyperboloids and paraboloids along an axis their reach over the range of that axis."""
    clip_min = np.full(3, -BOUND_HUGE) if clip_min is None else np.array(clip_min, np.float64)
    clip_max = np.full(3, BOUND_HUGE) if clip_max is None else np.array(clip_max, np.float64)
    q = np.where(np.abs(q) < EPSILON, 0.0, q)
    squares, linear, constant = np.diag(q)[:3].copy(), q[:3, 3].copy(), float(q[3, 3])
    if q[0, 1] != 0 or q[0, 2] != 0 or q[1, 2] != 0:
        limit = ParserBox.from_min_max(clip_min, clip_max)
        return limit if _volume_between(clip_min, clip_max) < old.volume() else old
    centre = np.zeros(3)
    if np.any(linear != 0):
        for k in range(3):
            if squares[k] != 0:
                centre[k] = -linear[k] / squares[k]
            elif linear[k] != 0:
                centre[k] = constant / (2.0 * linear[k])
        linear = linear + squares * centre
        constant -= float(sum(centre[k] * (squares[k] * centre[k] + 2.0 * linear[k]) for k in range(3)))
    clip_min, clip_max = clip_min - centre, clip_max - centre
    if squares[0] < 0:
        squares, linear, constant = -squares, -linear, -constant
    new_min, new_max = np.full(3, -BOUND_HUGE / 2), np.full(3, BOUND_HUGE / 2)
    _bound_form(squares, linear, constant, clip_min, clip_max, new_min, new_max)
    new_min, new_max = np.maximum(new_min, clip_min), np.minimum(new_max, clip_max)
    if not _volume_between(new_min, new_max) < old.volume():
        return old
    box = ParserBox.from_min_max(new_min + centre, new_max + centre)
    return ParserBox.unbounded() if np.any(box.lengths > CRITICAL_LENGTH) else box


def _bound_form(squares, linear, constant, clip_min, clip_max, new_min, new_max):
    """Narrow ``new_min``/``new_max`` (in place) to the centred quadric's reach where POV-Ray
    knows its form; any other form keeps them."""
    positive, zero = squares > 0, squares == 0
    signs = np.sign(squares)
    odd = [k for k in range(3) if np.all(signs[k] != np.delete(signs, k))] if not zero.any() else []
    others = lambda k: [j for j in range(3) if j != k]
    if constant < 0 and positive.sum() + zero.sum() == 3 and zero.sum() <= 1:
        # an ellipsoid, or an elliptic cylinder along the axis whose square is missing
        for k in np.nonzero(positive)[0]:
            half = math.sqrt(-constant / squares[k])
            new_min[k], new_max[k] = -half, half
    elif odd and squares[0] > 0 and constant == 0:
        # a cone along the axis whose square's sign differs: its radii at the range's ends
        k = odd[0]
        reach = [math.sqrt(1.0 / abs(squares[m])) for m in range(3)]
        for j in others(k):
            r = max(abs(t * reach[j] / reach[k]) for t in (clip_min[k], clip_max[k]))
            new_min[j], new_max[j] = -r, r
    elif odd and squares[0] > 0 and (constant > 0) == (odd[0] == 0) and constant != 0:
        # a hyperboloid along that axis (POV-Ray's widths, which leave the constant out)
        k = odd[0]
        for j in others(k):
            widths = ((1.0 + abs(squares[k]) * (t * t)) / abs(squares[j]) for t in (clip_min[k], clip_max[k]))
            r = max(math.sqrt(w) for w in widths)
            new_min[j], new_max[j] = -r, r
    elif constant == 0:
        _bound_paraboloid(squares, linear, clip_min, clip_max, new_min, new_max)


def _bound_paraboloid(squares, linear, clip_min, clip_max, new_min, new_max):
    """An elliptic paraboloid opening along the axis with no square: its radii at the range's ends,
    the axis cut at its vertex (on the side POV-Ray reads from the signs, per axis as it does)."""
    for k in range(3):
        j1, j2 = [j for j in range(3) if j != k]
        if squares[k] != 0 or linear[k] == 0 or not squares[j1] * squares[j2] > 0:
            continue
        side = linear[0] * squares[1] if k == 0 else linear[k]      # POV-Ray's own test per axis
        low = max(0.0, clip_min[k]) if side < 0 else clip_min[k]
        high = min(0.0, clip_max[k]) if side > 0 else clip_max[k]
        for j in (j1, j2):
            r = max(math.sqrt(abs(2.0 * linear[k] * t / squares[j])) for t in (low, high))
            new_min[j], new_max[j] = -r, r
        if side < 0:
            new_min[k] = max(0.0, clip_min[k])
        if side > 0:
            new_max[k] = min(0.0, clip_max[k])
        return


def _volume_between(mins, maxs) -> float:
    lengths = maxs - mins
    return float(lengths[0] * lengths[1] * lengths[2])


def _unbounded(node, after) -> ParserBox:
    return ParserBox.unbounded()


def _csg(node: CSG, after) -> ParserBox:
    """A union's, merge's, intersection's or difference's box (Compute_BBox of its members as
    they are), moved step by step; a text is POV-Ray's union of glyphs whose boxes are the font's
    glyph headers' (the union's own box here, ``CSG.widen_bounds``), a text of spaces only too."""
    if getattr(node, "text_of_spaces", False) or node.items and all(isinstance(item, Glyph) for item in node.items):
        lo, hi = node.local_bounds()
        return _stepwise(ParserBox.from_min_max(lo, hi), node, after)
    whole_clips = getattr(node, "whole_clips", None)
    if whole_clips:             # a union clipped as a whole (tracer/clip.py clips it member by member)
        members = [item.target if isinstance(item, Clipped) else item for item in node.items]
        own = _stepwise(_members_box(node, members), node, after)
        return _smaller(own, whole_clips, node.steps + after)
    return _stepwise(_members_box(node), node, after)


def _members_box(node: CSG, members=None) -> ParserBox:
    if isinstance(node, (Intersection, Difference)):
        mins, maxs = np.full(3, -BOUND_HUGE), np.full(3, BOUND_HUGE)
        # a difference is POV-Ray's intersection with the subtracted members inverted
        subtracted = node.items[1:] if isinstance(node, Difference) else []
        quadrics = []           # bounded last, within the others' overlap
        for item in node.items:
            turned = any(item is s for s in subtracted)
            if isinstance(item, Plane):
                # (a plane inverted is a plane turned over: a subtracted one bounds by its other side)
                extent = _solid_extent(item, turned)
            elif item.inverse != turned or isinstance(item, HeightField):
                continue
            elif isinstance(item, Quadric):
                quadrics.append(item)
                continue
            else:
                extent = _solid_extent(item)
            if extent is not None:
                mins, maxs = np.maximum(mins, extent[0]), np.minimum(maxs, extent[1])
        for item in quadrics:
            lo, hi = quadric_form_box(_placed_form(item), parser_box(item), mins, maxs).min_max()
            mins, maxs = np.maximum(mins, lo), np.minimum(maxs, hi)
    elif node.carried_lights or (isinstance(node, LightGroup) and node.group_lights):
        return ParserBox.unbounded()        # a light source among the members has no bounds
    else:
        mins, maxs = np.full(3, BOUND_HUGE), np.full(3, -BOUND_HUGE)
        for item in node.items if members is None else members:
            lo, hi = parser_box(item).min_max()
            mins, maxs = np.minimum(mins, lo), np.maximum(maxs, hi)
    huge = ParserBox.unbounded()
    if np.any(mins > maxs) or float(np.prod(maxs - mins)) >= huge.volume():
        return huge
    box = ParserBox.from_min_max(mins, maxs)
    return huge if np.any(box.lengths > CRITICAL_LENGTH) else box


def _limited(node, after) -> ParserBox:
    """clipped_by and bounded_by: the object's own box, or its solids' where that is smaller (a
    clipped quadric's own box is first bounded within its clips' overlap)."""
    steps = node.steps + after
    solids = node.clips if isinstance(node, Clipped) else node.solids
    if isinstance(node, Clipped) and isinstance(node.target, Quadric):
        mins, maxs = _overlap_of(solids)
        own = _stepwise(quadric_form_box(_placed_form(node.target), parser_box(node.target), mins, maxs),
                        node, after)
    else:
        own = parser_box(node.target, steps)
    return _smaller(own, solids, steps)


def _placed_form(quadric: Quadric) -> np.ndarray:
    """The quadric's 4x4 form in its parent's space (POV-Ray transforms the coefficients)."""
    inverse = quadric.transform.inverse
    return inverse.T @ quadric.q @ inverse


def _overlap_of(solids):
    """The overlap (mins, maxs) of the (not inverted) solids' boxes, an axis-aligned plane's
    half-space as its box; BOUND_HUGE where none limits."""
    mins, maxs = np.full(3, -BOUND_HUGE), np.full(3, BOUND_HUGE)
    for solid in solids:
        # (POV-Ray inverts a plane by turning it over, without the flag that leaves a solid out)
        extent = None if solid.inverse and not isinstance(solid, Plane) else _solid_extent(solid)
        if extent is not None:
            mins, maxs = np.maximum(mins, extent[0]), np.minimum(maxs, extent[1])
    return mins, maxs


def _solid_extent(solid, turned: bool = False):
    """(mins, maxs) of a solid in an overlap: an axis-aligned plane's half-space as its box (the other
    side's where ``turned``), None for any other plane (it limits nothing)."""
    if isinstance(solid, Plane):
        half = half_space_box(solid, turned)
        return None if half is None else tuple(np.clip(v, -BOUND_HUGE, BOUND_HUGE) for v in half)
    return parser_box(solid).min_max()


def _smaller(own: ParserBox, solids, steps) -> ParserBox:
    """The overlap of the (not inverted) ``solids``' boxes where its volume is below ``own``'s
    (as POV-Ray's parser ends an object's modifiers)."""
    mins, maxs = np.full(3, -BOUND_HUGE), np.full(3, BOUND_HUGE)
    for solid in solids:
        if not solid.inverse:
            lo, hi = parser_box(solid, steps).min_max()
            mins, maxs = np.maximum(mins, lo), np.minimum(maxs, hi)
    limit = ParserBox.from_min_max(mins, maxs)
    return limit if limit.volume() < own.volume() else own


_RULES = [(Instance, _instance), (EmptySolid, _empty), (Bounded, _limited), (Clipped, _limited),
          (Sphere, _sphere), (Cone, _cone), (Disc, _disc), (Blob, _blob), (Ovus, _ovus), (Polygon, _polygon),
          (Quadric, _quadric), (Mesh, _mesh), (CSG, _csg), (Plane, _unbounded)]
