"""The scene's plain primitives flattened into arrays, for the compiled kernels.

Spheres, boxes, planes, cones, cylinders, discs, quadrics, tori and
isosurfaces reached from the top through plain unions and instances become
rows of arrays: a kind, the inverse of the whole transform from world to
object space (so a ray is carried down in one step, as instancing by inverse
ray transformation does level by level), the shape's parameters, and what
shading needs (texture id, the frame its texture point lives in, whether it
casts shadows).  CSG of them becomes a row holding a post-order program of
interval-list operations over its leaves' rows; an isosurface's function
becomes a stack-machine program (``tracer/functions/program.py``).  A
bounding hierarchy over the rows' world boxes lets the kernel skip most of
them.  Everything else (CSG of height fields or julia fractals, which POV-Ray
decides by point-inside tests, robust isosurfaces ...) stays a numpy node; of a
plain union only the members that are not flat do (the union's nearest hit is its
nearest member's).  The scene's closest hit is the nearer of the two answers.
"""
from __future__ import annotations

from functools import partial

import numpy as np

from . import box_hierarchy, noise
from .clip import Bounded, Clipped
from .compiled.layout import (ANY_CASTER, BOUND, CASTS_SHADOW, CLIP, CSG, DIFFERENCE, HEIGHT_FIELD, HF, HF_FIELDS,
                              HIERARCHY_DEPTH, INSTANCE, INSTANCE_ROW, INTERSECTION, INVERT, ISO, ISO_FIELDS,
                              ISO_NORMALS, ISOSURFACE, LEAF, MAX_CROSSINGS, MAX_DEPTH, NEAREST, NEAREST_CASTER,
                              PARAMETERS, PARAMETRIC, ROUND_SPHERE, SHADE_SHIFT, UNION, Geometry, table_row)
from .csg import Difference, EmptySolid, Intersection, Merge, Union
from .flat_instances import Instancing, joined_hierarchies, shading_rows
from .functions.program import OP, program
from .hit import Hit
from .instance import Instance
from .mesh_walk import walks_to_nearest
from .node import transformed_boxes
from .parametric_table import place_programs
from .shapes.base import MORE, Primitive
from .shapes.disc import Disc
from .shapes.height_field import HeightField
from .shapes.isosurface import Isosurface
from .shapes.lemon import Lemon
from .shapes.parametric import Parametric
from .shapes.sphere import Sphere
from .transform import IDENTITY
from .visibility import hidden_bits, subtree_hidden_bits

CSG_OPERATIONS = {Union: UNION, Merge: UNION, Intersection: INTERSECTION, Difference: DIFFERENCE}
LEAF_SIZE = 4
SAH_LIMIT = box_hierarchy.SAH_LIMIT
# Instances are flattened (one row per placed primitive) up to this many rows.
MAX_ROWS = 200_000
# the most crossings (max_trace) the kernel keeps for an isosurface
ISO_MAX_TRACE = 16


def _iso_program(shape):
    """The isosurface's function as a stack-machine program, or None when the kernel cannot search it
    (interval arithmetic, exact gradients, a function only numpy computes)."""
    if shape.robust or shape.normal_method not in ISO_NORMALS or shape.max_trace > ISO_MAX_TRACE:
        return None
    generator = noise.settings.generator
    cached = getattr(shape, "_program", None)
    if cached is None or cached[0] != generator:
        shape._program = cached = (generator, program(shape.function, generator))
    return cached[1]


def _kind(shape) -> int:
    """The row kind of a shape the kernels trace; -1 for the others."""
    if isinstance(shape, Primitive) and shape.kernels is not None:
        return shape.row_kind
    t = type(shape)
    if t is Isosurface:
        return ISOSURFACE if _iso_program(shape) is not None else -1
    if t is Parametric:
        return PARAMETRIC
    return HEIGHT_FIELD if t is HeightField else -1


def _parameters(shape) -> tuple[int, list]:
    """(row kind, the row's own numbers) of a shape the kernels trace; kind -1 for the others."""
    kind = _kind(shape)
    # (a kind of primitive with no numbers of its own, a sphere's, is not asked)
    own = kind >= 0 and isinstance(shape, Primitive) and type(shape).parameters is not Primitive.parameters
    return kind, (shape.parameters() if own else [])


def _round_spheres(m):
    """World (centres, radii) of unit spheres placed by matrices ``m`` (k, 4, 4).

    A radius is nan where the transform does not leave the sphere round
    (M^T M is not a multiple of the identity).
    """
    lin = m[:, :3, :3]
    g = np.einsum("kji,kjl->kil", lin, lin)
    s2 = np.trace(g, axis1=1, axis2=2) / 3.0
    off = np.abs(g - s2[:, None, None] * np.eye(3)).max(axis=(1, 2))
    radius = np.where((s2 > 0) & (off <= 1e-12 * s2), np.sqrt(np.maximum(s2, 0.0)), np.nan)
    return m[:, :3, 3], radius


def _is_flat_shape(node) -> bool:
    return _kind(node) >= 0 and not node.inverse


class _Row:
    __slots__ = ("shape", "world", "texture", "frame", "casts", "program", "in_tree", "table", "level")

    def __init__(self, shape, world, texture, frame, casts, program=None, in_tree=True, table=None):
        self.shape, self.world, self.texture, self.frame, self.casts = shape, world, texture, frame, casts
        self.program = program      # a CSG row's operations [(op, arg, tolerance)]
        self.in_tree = in_tree      # False for a CSG program's leaves
        self.table = table          # an INSTANCE row's bottom table (tracer/flat_instances.py)
        self.level = None           # a bottom table's row: that table (None: the top level's)


def _program(node, parent, texture, frame, casts, rows, program, budget, inverted=False, inner_seen=False):
    """Append ``node``'s post-order CSG program; returns its most crossings, or None.  ``inverted``:
    the node asked inverted once more (a subtracted member).  A subtree with a surface without volume
    is inverted member by member, as POV-Ray inverts it (tracer/csg.py), others as a whole (INVERT).
    ``inner_seen``: a ray may reach a plain union's crossings inside its solid, which POV-Ray keeps and
    the kernels' union drops, through crossings without a surface (a disc beyond its rim, an open
    lemon's caps) or surfaces that let light through: such a union is left to numpy's (None)."""
    world = node.transform.then(parent) if node.transform is not IDENTITY else parent
    if node.texture_id >= 0:
        texture, frame = node.texture_id, parent
    kind = _kind(node)
    flip = node.inverse != inverted
    whole = True                    # inverted as a whole (INVERT below), not by its members
    if kind == HEIGHT_FIELD or getattr(node, "csg_by_points", False):
        # height fields (walked for their first cell only) and julia fractals (one crossing) are
        # in CSG by POV-Ray's point-inside tests (tracer/point_csg.py), not interval lists
        return None
    if kind >= 0:                   # a primitive leaf (inverse ones too: INVERT below)
        if len(rows) >= budget or walks_to_nearest(node):
            # (a mesh without inside_vector lists the crossings of its walk in CSG: tracer/mesh_walk.py)
            return None
        program.append((LEAF, len(rows), 0.0))
        rows.append(_Row(node, world, texture, frame, casts, in_tree=False))
        # an isosurface: its roots, an entry and an exit wall
        most = node.max_trace + 2 if kind == ISOSURFACE else node.most_crossings
    elif type(node) in CSG_OPERATIONS and node.items:
        if type(node) is Union and inner_seen and not flip and len(node.items) > 1:
            return None
        op, most = CSG_OPERATIONS[type(node)], 0
        whole = not flip or _solid_throughout(node)
        if not whole:               # POV-Ray's inverted union: the intersection of its members inverted ...
            op = INTERSECTION if op == UNION else UNION
        # (... its inverted intersection the merge of them; a difference's subtracted members the other way)
        asked = node.members_inverted(False if whole else flip)
        for k, child in enumerate(node.items):
            # a subtracted solid is taken away (DIFFERENCE); what holds a surface without volume is
            # intersected, asked inverted (its inverse never inside where the surface is in the tree)
            by_members = whole and k and op == DIFFERENCE and not _solid_throughout(child)
            got = _program(child, world, texture, frame, casts, rows, program, budget,
                           True if by_members else (asked[k] if not whole else False), inner_seen)
            if got is None:
                return None
            most += got
            if k:
                program.append((INTERSECTION if by_members else op, 0, node.tolerance()))
    elif type(node) is Clipped:
        # the target's crossings, kept where they lie inside every clipping solid
        most = _program(node.target, world, texture, frame, casts, rows, program, budget, False, inner_seen)
        for clip in node.clips:
            if most is None or _program(clip, world, texture, frame, casts, rows, program, budget) is None:
                return None
            program.append((CLIP, 0, 0.0))
    elif type(node) is Bounded:
        # the target's crossings, kept for the rays that meet every culling solid ahead
        most = _program(node.target, world, texture, frame, casts, rows, program, budget, False, inner_seen)
        for solid in node.culling_solids():
            if most is None or _program(solid, world, texture, frame, casts, rows, program, budget) is None:
                return None
            program.append((BOUND, 0, 0.0))
    elif type(node) is Instance:
        # the placed object inverted as it is inverted
        most, whole = _program(node.target, world, texture, frame, casts, rows, program, budget, flip,
                               inner_seen), False
    else:
        return None
    if most is None or most > MAX_CROSSINGS:
        return None
    if whole and flip and node.has_inside:
        program.append((INVERT, 0, 0.0))
    return most


def _solid_throughout(node) -> bool:
    """Whether every shape in ``node``'s tree has an inside (no triangle, polygon, patch or mesh
    without inside_vector): then inverting it as a whole and member by member agree."""
    stack = [node]
    while stack:
        n = stack.pop()
        if not n.has_inside:
            return False
        stack.extend(n.children())
    return True


def _has_ghost_crossings(node) -> bool:
    """Whether ``node``'s tree holds a shape with crossings that bound its solid without a surface
    (a disc beyond its rim, an open lemon's caps: GHOST in tracer/shapes/base.py)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, Disc) or (isinstance(n, Lemon) and n.open):
            return True
        stack.extend(n.children())
    return False


def _stack_depth(program) -> int:
    depth = top = 0
    for op, _, _ in program:
        top += 1 if op == LEAF else (0 if op == INVERT else -1)
        depth = max(depth, top)
    return depth


def _csg_row(node, parent, texture, frame, casts, rows, budget, see_through=frozenset()) -> bool:
    """A CSG node of plain primitives as one row (its program) and its leaves' rows; ``see_through``: the
    texture ids that may let light through, by which a ray sees a plain union's inner crossings (made
    again as a program whose inside is seen into: ``_program``'s ``inner_seen``)."""
    start = len(rows)
    world = node.transform.then(parent) if node.transform is not IDENTITY else parent
    inner_seen = _has_ghost_crossings(node)
    while True:
        program = []
        rows.append(None)           # the CSG row itself, filled in below
        if (_program(node, parent, texture, frame, casts, rows, program, budget, inner_seen=inner_seen) is None
                or _stack_depth(program) > MAX_DEPTH):
            del rows[start:]
            return False
        if inner_seen or not any(max(r.texture, 0) in see_through for r in rows[start + 1:]):
            break
        del rows[start:]
        inner_seen = True
    rows[start] = _Row(node, world, texture, frame, casts, program=program)
    return True


def _bounded_member_row(member, bounded, parent, texture, frame, casts, rows, budget) -> bool:
    """One member of a bounded union as a row of its own, culled by the union's bounds (so the
    union keeps its members' surfaces): the member's program, then each culling solid's and BOUND."""
    start, program = len(rows), []
    rows.append(None)
    world = bounded.transform.then(parent) if bounded.transform is not IDENTITY else parent
    union = bounded.target
    if bounded.texture_id >= 0:
        texture, frame = bounded.texture_id, parent
    union_world = union.transform.then(world) if union.transform is not IDENTITY else world
    union_texture, union_frame = (union.texture_id, world) if union.texture_id >= 0 else (texture, frame)
    ok = _program(member, union_world, union_texture, union_frame, casts, rows, program, budget,
                  inner_seen=_has_ghost_crossings(member)) is not None
    for solid in bounded.culling_solids():
        ok = ok and _program(solid, world, texture, frame, casts, rows, program, budget) is not None
        program.append((BOUND, 0, 0.0))
    if not ok or _stack_depth(program) > MAX_DEPTH:
        del rows[start:]
        return False
    member_world = member.transform.then(union_world) if member.transform is not IDENTITY else union_world
    rows[start] = _Row(_BoundedMember(member, bounded), member_world, union_texture, union_frame, casts,
                       program=program)
    return True


class _BoundedMember:
    """The shape of a bounded union's member row: the member's box, the union's ids."""

    def __init__(self, member, bounded):
        self.member, self.inverse, self.leaf_id = member, False, member.leaf_id

    def local_bounds(self):
        return self.member.local_bounds()


def _collect(node, parent, texture, frame, casts, rows, budget, instancing=None, see_through=frozenset()) -> bool:
    """Rows for ``node`` placed by ``parent``; False when part of it is not flat.  ``casts``: the
    visibility bits its rows get (``layout.CASTS_SHADOW``, and the flags of ``tracer/visibility.py``);
    ``instancing``: where objects placed many times become one INSTANCE row each (None: flattened)."""
    world = parent if node.transform is IDENTITY else node.transform if parent is IDENTITY else (
        node.transform.then(parent))
    casts |= hidden_bits(node)
    if node.no_shadow:                      # a union's member (or a placement) made no_shadow casts none
        casts &= ~CASTS_SHADOW
    if node.texture_id >= 0:
        # the texture point of everything below is taken in this node's parent space
        texture, frame = node.texture_id, parent
    if _is_flat_shape(node):
        if len(rows) >= budget:
            return False
        rows.append(_Row(node, world, texture, frame, casts))
        return True
    if type(node) is Bounded and type(node.target) is Union and not node.target.inverse:
        return all(_bounded_member_row(m, node, parent, texture, frame, casts, rows, budget)
                   for m in node.target.items)
    if type(node) in (Merge, Intersection, Difference, Clipped, Bounded):
        # a flag inside a CSG hides the whole of it (the SDL allows flags inside clips and bounds only)
        return _csg_row(node, parent, texture, frame, casts | subtree_hidden_bits(node), rows, budget, see_through)
    if node.inverse:
        return False
    if type(node) is Union or type(node) is EmptySolid:
        return all(_collect(c, world, texture, frame, casts, rows, budget, instancing, see_through) for c in node.items)
    if type(node) is Instance:
        table = None if instancing is None else instancing.table(node, budget)
        if table is not None:
            if len(rows) >= budget:
                return False
            rows.append(_Row(node, world, texture, frame, casts, table=table))
            return True
        return _collect(node.target, world, texture, frame, casts, rows, budget, instancing, see_through)
    return False


def _bottom_kind(row) -> bool:
    """Whether a row may lie in a bottom table: bounded, and answered whole by the closest-hit walk
    (an isosurface's or height field's normal is found after it, from the row the hit reports)."""
    if not row.program and _kind(row.shape) in (ISOSURFACE, HEIGHT_FIELD, PARAMETRIC):
        return False
    if not row.in_tree:
        return True
    box = None if row.shape.inverse else row.shape.local_bounds()
    return box is not None and bool(np.isfinite(np.asarray(box, dtype=np.float64)).all())


def split_flat(objects, instancing=False, keep_leaves=False, see_through=frozenset()):
    """(rows of flat primitives, the objects that stay numpy nodes).  With ``instancing``, objects
    placed many times become bottom tables (``tracer/flat_instances.py``); ``keep_leaves``: their
    hits keep the leaf of the row hit (uv mapping and vertex textures look shapes up by it)."""
    rows, rest = [], []
    collect = partial(_collect, see_through=see_through)
    tables = Instancing(objects, collect, _bottom_kind, keep_leaves) if instancing else None
    for obj in objects:
        mine, casts = [], 0 if obj.no_shadow else CASTS_SHADOW
        if collect(obj, IDENTITY, -1, IDENTITY, casts, mine, MAX_ROWS - len(rows), tables):
            _place(rows, mine)
        elif _splittable(obj):
            kept = _flat_members(obj, IDENTITY, -1, IDENTITY, casts, rows, tables, see_through)
            if kept is not None:
                rest.append(kept)
        else:
            rest.append(obj)
    return rows, rest


def _place(rows, mine):
    """Append rows ``mine`` to ``rows``: programs name their leaves by row, so they are shifted to
    where the rows land."""
    for row in mine:
        if row.program:
            row.program = [(op, arg + len(rows) if op == LEAF else arg, tol) for op, arg, tol in row.program]
    rows.extend(mine)


def _splittable(node) -> bool:
    """Whether ``node`` is a plain union, whose nearest hit is its nearest member's: its flat members
    may go to the rows and the others stay a numpy node (a merge's or any CSG's may not)."""
    return type(node) is Union and not node.inverse and bool(node.items)


def _flat_members(node, parent, texture, frame, casts, rows, instancing, see_through=frozenset()):
    """A plain union that is not flat as a whole, placed by ``parent``: rows for its flat members
    (a member union split the same way) appended to ``rows``, and the union kept as a numpy node
    with only the other members (a copy; the union itself when none is flat; None when all are)."""
    world = parent if node.transform is IDENTITY else node.transform if parent is IDENTITY else (
        node.transform.then(parent))
    casts |= hidden_bits(node)
    if node.no_shadow:
        casts &= ~CASTS_SHADOW
    if node.texture_id >= 0:
        texture, frame = node.texture_id, parent
    kept = []
    for child in node.items:
        mine = []
        if _collect(child, world, texture, frame, casts, mine, MAX_ROWS - len(rows), instancing, see_through):
            _place(rows, mine)
        elif _splittable(child):
            rest = _flat_members(child, world, texture, frame, casts, rows, instancing, see_through)
            if rest is not None:
                kept.append(rest)
        else:
            kept.append(child)
    if not kept:
        return None
    return node.with_members(kept)


def _world_boxes(rows):
    """World boxes (lo (n, 3), hi (n, 3)) of the rows; nan rows for the unbounded."""
    n = len(rows)
    local = np.full((n, 2, 3), np.nan)
    for i, r in enumerate(rows):
        b = r.table.box if r.table is not None else (
            None if (r.shape.inverse or not r.in_tree) else r.shape.local_bounds())
        if b is not None:
            local[i] = b
    return transformed_boxes(local, np.array([r.world.matrix for r in rows]).reshape(n, 4, 4))


def _parameter_table(params) -> np.ndarray:
    """The rows' own numbers as the table ``par`` (n, PARAMETERS), zero padded; the rows with as
    many numbers as one another filled together."""
    par = np.zeros((len(params), PARAMETERS))
    lengths = np.fromiter((len(p) for p in params), dtype=np.int64, count=len(params))
    for length in np.unique(lengths).tolist():
        if length:
            rows = np.nonzero(lengths == length)[0]
            numbers = np.array([params[i] for i in rows.tolist()], dtype=np.float64)
            par[rows, :length] = numbers.reshape(len(rows), length)
    return par


def _never_overflows(kind) -> bool:
    """Whether a class of primitives keeps no numbers beyond its row's (``Primitive``'s own methods)."""
    return kind.more_parameters is Primitive.more_parameters and kind.overflow_rows is Primitive.overflow_rows


def _with_overflow_rows(par, rows, kinds):
    """The table ``par`` with the primitives' overflow rows below it, each row pointing at its own;
    rows whose shape hands out the same rows (a declared mesh placed many times) share one copy."""
    blocks = [par]
    at = len(par)
    placed = {}             # id(overflow rows) -> where they start (each kept alive in ``blocks``)
    # (the kinds of primitive that never have numbers beyond their row's are not asked)
    types = [type(r.shape) for r in rows]
    asked = {t for t in set(types) if t is Parametric or (issubclass(t, Primitive) and not _never_overflows(t))}
    for i in ([i for i, t in enumerate(types) if t in asked] if asked else ()):
        r = rows[i]
        if kinds[i] >= 0 and not r.program:
            overflow = r.shape.overflow_rows()
            if id(overflow) in placed:
                par[i, MORE] = placed[id(overflow)]
            elif len(overflow):
                par[i, MORE] = placed[id(overflow)] = at
                blocks.append(overflow)
                at += len(overflow)
    return np.ascontiguousarray(np.vstack(blocks)) if len(blocks) > 1 else par


def _with_bottom_tables(rows):
    """(the top level's rows, then each bottom table's, its programs' leaves and its rows' classes
    (``casts`` above ``layout.SHADE_SHIFT``) moved to where they land; the tables in order)."""
    out, tables, seen = list(rows), [], set()
    for r in rows:
        table = r.table
        if table is None or id(table) in seen:
            continue
        seen.add(id(table))
        tables.append(table)
        table.start = start = len(out)
        for b, cls in zip(table.rows, table.row_class):
            program = b.program and [(op, arg + start if op == LEAF else arg, tol) for op, arg, tol in b.program]
            row = _Row(b.shape, b.world, b.texture, b.frame, b.casts | (cls << SHADE_SHIFT), program, b.in_tree)
            row.level = table
            out.append(row)
    return out, tables


def _per_ray(limit, n) -> np.ndarray:
    """A ray limit (tmin or tmax: one number or one per ray) as the kernels take it: n float64s."""
    if type(limit) is np.ndarray and limit.shape == (n,) and limit.dtype == np.float64 \
            and limit.flags.c_contiguous:
        return limit
    return np.ascontiguousarray(np.broadcast_to(np.asarray(limit, np.float64), (n,)))


class FlatPrimitives:
    """Rows of plain primitives and their hierarchy, answered by the compiled kernel."""

    def __init__(self, rows, kernels):
        self.kernels = kernels
        rows, tables = _with_bottom_tables(rows)
        n = len(rows)
        self.count = n
        kinds, params = zip(*[(CSG, []) if r.program else (INSTANCE, []) if r.table is not None
                              else _parameters(r.shape) for r in rows]) if rows else ((), ())
        self.kind = np.array(kinds, dtype=np.int64)
        self.par = _parameter_table(params)
        self.par = _with_overflow_rows(self.par, rows, self.kind)
        # spheres left round by their transforms are crossed in world space, untransformed
        spheres = np.array([i for i, r in enumerate(rows) if self.kind[i] == Sphere.row_kind and r.in_tree], dtype=np.int64)
        if len(spheres):
            m = np.array([rows[i].world.matrix for i in spheres])
            centre, radius = _round_spheres(m)
            round_ = np.isfinite(radius)
            self.kind[spheres[round_]] = ROUND_SPHERE
            self.par[spheres[round_], :3] = centre[round_]
            self.par[spheres[round_], 3] = radius[round_]
        self.inv = np.ascontiguousarray(np.array([r.world.inverse[:3, :4] for r in rows]).reshape(n, 3, 4))
        self.casts = np.array([int(r.casts) for r in rows], dtype=np.int64)
        self.texture = np.array([r.texture for r in rows], dtype=np.int32)
        self.leaf = np.array([r.shape.leaf_id for r in rows], dtype=np.int32)
        # texture points: world points carried into each row's texture frame
        frames = np.array([r.frame.inverse[:3, :4] for r in rows]).reshape(n, 3, 4)
        self.plain_frame = np.array([r.frame is IDENTITY or r.frame.is_identity for r in rows], dtype=bool)
        self.frame = frames
        self.all_plain_frames = bool(self.plain_frame.all())
        self._build_programs(rows)
        self._build_isosurfaces(rows)
        self._build_height_fields(rows)
        lo, hi = _world_boxes(rows) if rows else (np.zeros((0, 3)), np.zeros((0, 3)))
        in_tree = np.array([r.in_tree and r.level is None for r in rows], dtype=bool)
        finite = np.isfinite(lo).all(axis=1) & np.isfinite(hi).all(axis=1)
        self.unbounded = np.nonzero(in_tree & ~finite)[0].astype(np.int64)
        bounded = np.nonzero(in_tree & finite)[0].astype(np.int64)
        # CSG rows cost many primitives' work, instances many rows': each gets a leaf (and so a box
        # test) of its own (the walk enters an instance from a leaf holding it alone)
        alone = np.isin(self.kind[bounded], (CSG, INSTANCE))
        trees = [self._hierarchy(bounded, lo[bounded], hi[bounded], alone)]
        for table in tables:                # each bottom table's own tree, over its rows' boxes
            mine = np.arange(table.start, table.start + len(table.rows))
            mine = mine[[r.in_tree for r in table.rows]]
            trees.append(self._hierarchy(mine, lo[mine], hi[mine], np.isin(self.kind[mine], (CSG,))))
        (self.node_lo, self.node_hi, self.node_left, self.node_right, self.node_first, self.node_count,
         self.node_axis, self.order), roots = joined_hierarchies(trees)
        if tables:
            for table, root in zip(tables, roots[1:]):
                table.root = root
            self._add_shading_rows(rows)

    def _build_programs(self, rows):
        first, count, ops = np.zeros(len(rows), np.int64), np.zeros(len(rows), np.int64), []
        for i, r in enumerate(rows):
            if r.program:
                first[i], count[i] = len(ops), len(r.program)
                ops.extend(r.program)
        self.prog_first, self.prog_count = first, count
        self.prog_op = np.array([op for op, _, _ in ops], dtype=np.int64)
        self.prog_arg = np.array([arg for _, arg, _ in ops], dtype=np.int64)
        self.prog_tol = np.array([tol for _, _, tol in ops], dtype=np.float64)

    def _build_isosurfaces(self, rows):
        """The isosurfaces' table, their programs end to end, and a steepest slope per isosurface."""
        shapes, table, code, constants = [], [], [], []
        for i in np.nonzero(self.kind == ISOSURFACE)[0]:
            shape = rows[i].shape
            if not any(shape is s for s in shapes):
                prog = _iso_program(shape)
                c = prog.code.copy()
                c[c[:, 0] == OP["CONST"], 1] += sum(len(k) for k in constants)   # into all constants
                table.append(table_row(
                    ISO, SPHERE_CONTAINER=float(shape.container == "sphere"), LO=shape.lo, HI=shape.hi,
                    CENTER=shape.center, RADIUS=shape.radius, THRESHOLD=shape.threshold, ACCURACY=shape.accuracy,
                    MAX_GRADIENT=shape.max_gradient, MAX_TRACE=shape.max_trace, OPEN=float(shape.open),
                    NORMAL_METHOD=ISO_NORMALS[shape.normal_method], FIRST=sum(len(k) for k in code),
                    LENGTH=len(c)))
                shapes.append(shape)
                code.append(c)
                constants.append(prog.constants)
            self.par[i, 0] = next(k for k, s in enumerate(shapes) if s is shape)
        place_programs(self.par, rows, np.nonzero(self.kind == PARAMETRIC)[0], code, constants)
        self.isosurfaces = shapes
        self.iso = np.array(table, dtype=np.float64).reshape(-1, ISO_FIELDS)
        self.fn_code = np.ascontiguousarray(np.concatenate(code) if code else np.zeros((0, 2), np.int64))
        self.fn_constants = np.concatenate(constants) if constants else np.zeros(1)
        # the noise tables (functions, normal patterns and fog turbulence in the kernel use them)
        self.noise_values, self.noise_hash = noise.tables()
        self.iso_gradient = np.zeros(len(shapes))

    def _build_height_fields(self, rows):
        """The height fields' table (``kernels.HF_FIELDS`` per shape) and their arrays end to end in
        ``hf_data``: heights, the pyramid's minima and maxima, its levels' offsets and widths, and
        the smooth normals."""
        shapes, table, parts = [], [], []
        size = lambda: sum(len(a) for a in parts)
        for i in np.nonzero(self.kind == HEIGHT_FIELD)[0]:
            shape = rows[i].shape
            if not any(shape is s for s in shapes):
                starts = {}
                for name, a in (("HEIGHTS", shape.h.ravel()), ("LO_ALL", shape._lo_all), ("HI_ALL", shape._hi_all),
                                ("OFFSETS", shape._offsets), ("WIDTHS", shape._widths),
                                ("NORMALS", shape.normals.ravel() if shape.smooth else ())):
                    starts[name] = size()
                    if len(a):
                        parts.append(np.asarray(a, dtype=np.float64))
                table.append(table_row(
                    HF, NX=shape.nx, NZ=shape.nz, **starts, TOP=len(shape.levels) - 1, YMIN=shape.ymin,
                    YMAX=shape.ymax, SMOOTH=float(shape.smooth), SCALE=shape.scale,
                    INVERSE=shape.transform.inverse[:3, :3].ravel(), LINEAR=shape.transform.matrix[:3, :3].ravel()))
                shapes.append(shape)
            self.par[i, 0] = next(k for k, s in enumerate(shapes) if s is shape)
        self.hf = np.array(table, dtype=np.float64).reshape(-1, HF_FIELDS)
        self.hf_data = np.concatenate(parts) if parts else np.zeros(1)

    @property
    def geometry(self) -> Geometry:
        """The arrays ``closest`` and ``trace_paths`` take for the rows (``layout.GEOMETRY``)."""
        return Geometry(**{name: getattr(self, name) for name in Geometry._fields})

    def report_slopes(self):
        """Hand the steepest slopes the kernel's searches met to the isosurfaces (POV-Ray's warning)."""
        for shape, slope in zip(self.isosurfaces, self.iso_gradient):
            shape.gradient_found = max(shape.gradient_found, float(slope))

    # -- the bounding hierarchy, as arrays --------------------------------------
    def _hierarchy(self, prims, lo, hi, alone):
        """The hierarchy over boxes lo, hi of rows ``prims`` (``box_hierarchy.build``); rows marked
        ``alone`` get leaves of their own.  Returns its arrays (node_lo, node_hi, left, right, first,
        count, axis, order), its root node 0, ``order`` as row numbers."""
        tree = box_hierarchy.build(lo, hi, alone, LEAF_SIZE, SAH_LIMIT, HIERARCHY_DEPTH)
        return tree[:-1] + (np.ascontiguousarray(np.asarray(prims, dtype=np.int64)[tree.order]),)

    def _add_shading_rows(self, rows):
        """The shading rows hits inside instances report (``flat_instances.shading_rows``), after the
        real rows: their textures, leaves and texture frames; each INSTANCE row's root and first one."""
        instances = np.nonzero(self.kind == INSTANCE)[0]
        texture, leaf, frame, plain = shading_rows([rows[i] for i in instances])
        self.par[instances, INSTANCE_ROW.ROOT] = [rows[i].table.root for i in instances]
        self.par[instances, INSTANCE_ROW.SHADING] = np.cumsum(
            [0] + [len(rows[i].table.classes) for i in instances[:-1]]) + self.count
        m = len(texture)
        self.texture = np.concatenate((self.texture, texture.astype(np.int32)))
        self.leaf = np.concatenate((self.leaf, leaf.astype(np.int32)))
        self.frame = np.concatenate((self.frame, frame))
        self.plain_frame = np.concatenate((self.plain_frame, plain))
        self.all_plain_frames = bool(self.plain_frame.all())
        # the kernels read a reported row's kind (never an isosurface's here)
        self.kind = np.concatenate((self.kind, np.full(m, INSTANCE, np.int64)))

    # -- queries ------------------------------------------------------------------
    def _run(self, o, d, tmin, tmax, mode, geometry=None):
        n = len(o)
        o = np.ascontiguousarray(o, dtype=np.float64)
        d = np.ascontiguousarray(d, dtype=np.float64)
        tmin, tmax = _per_ray(tmin, n), _per_ray(tmax, n)
        t = np.empty(n)
        prim = np.empty(n, np.int64)
        normal = np.zeros((n, 3))
        self.kernels.closest(o, d, tmin, tmax, mode, *(geometry or self.geometry), t, prim, normal)
        if self.isosurfaces:
            self.report_slopes()
        return t, prim, normal

    def hit(self, o, d, tmin, tmax, *, casters=False, mode=NEAREST) -> Hit:
        """Closest hit of each ray among the rows (world space), as the numpy nodes report it.

        With ``casters`` only shadow casters count, and no normal is computed; ``mode``
        NEAREST_IMAGE or NEAREST_REFLECTED: only the rows those rays see.
        """
        t, prim, normal = self._run(o, d, tmin, tmax, NEAREST_CASTER if casters else mode)
        found = prim >= 0
        safe = np.where(found, prim, 0)
        texture = np.where(found, self.texture[safe], -1).astype(np.int32)
        leaf = np.where(found, self.leaf[safe], -1).astype(np.int32)
        with np.errstate(invalid="ignore"):
            p = o + np.where(found, t, 0.0)[:, None] * d
        ppoint = p
        if not self.all_plain_frames:
            framed = np.nonzero(found & ~self.plain_frame[safe])[0]
            if len(framed):
                m = self.frame[prim[framed]]
                ppoint = p.copy()
                ppoint[framed] = np.einsum("nij,nj->ni", m[:, :, :3], p[framed]) + m[:, :, 3]
        return Hit(t, normal, texture, ppoint, leaf)

    def crossing(self, o, d, tmin, tmax) -> tuple:
        """(t, normal, leaf) of each ray's closest hit (t inf and leaf -1 on a miss): what a
        parse-time question (``trace()``, thousands a scene) needs, without ``hit``'s shading fields.
        The table's arrays are taken once, at the first question: a table asked questions is not
        changed afterwards."""
        geometry = self.__dict__.get("_query_geometry")
        if geometry is None:                 # a table built for questions is not changed after
            geometry = self._query_geometry = self.geometry
        t, prim, normal = self._run(o, d, tmin, tmax, NEAREST, geometry)
        return t, normal, np.where(prim >= 0, self.leaf[np.maximum(prim, 0)], -1)

    def blocked(self, o, d, tmin, tmax) -> np.ndarray:
        """Whether anything that casts shadows lies on each ray in (tmin, tmax)."""
        _, prim, _ = self._run(o, d, tmin, tmax, ANY_CASTER)
        return prim >= 0
