"""The uv coordinates of a surface hit, as POV-Ray 3.7's shapes define them (their UVCoord).

For uv_mapping (``tracer/uv_mapping.py``).  Each formula takes the hit in
the shape's own space (the inverse of all its transforms, as POV-Ray's
``Trans``/``UV_Trans``), so the map moves with the shape:

* **sphere** (spheres.cpp): with (x, y, z) the unit vector from the centre,
  v = 1/2 + asin(y) / pi; u = acos(x / r) / 2 pi with r = |(x, z)|, taken the
  other way round (2 pi minus) where z < 0; u = 0 at the poles (r^2 <= 1e-10).
* **box** (boxes.cpp): the point made 0..1 across the box, then a cube
  map by the face hit: -x (z/4, 1/3 + y/3), +x (3/4 - z/4, 1/3 + y/3),
  -y (1/4 + x/4, z/3), +y (1/4 + x/4, 1 - z/3), -z (1 - x/4, 1/3 + y/3),
  +z (1/4 + x/4, 1/3 + y/3).
* **ovus** (ovus.cpp): the sphere's, about the point half the top radius
  above the bottom sphere's centre.
* **sor** (sor.cpp): u the angle around y as the sphere's (from the point
  itself, not made unit first); v on segment j of n (heights y1..y2)
  (j + (y - y1) / (y2 - y1)) / n, on the base r / r_base - 1, on the cap
  2 - r / r_cap, with r the distance from the axis.
* **lathe** (lathe.cpp): u as the sor's; v = (j + w) / n on segment j of
  n at the spline's parameter w there (at most 1).
* **torus** (torus.cpp): u = 1 - (atan2(z, x) + pi) / 2 pi, and
  v = (atan2(y, |(x, z)| - R) + pi) / 2 pi around the tube.
* **mesh, mesh2** (mesh.cpp): the triangle's corner uv (``uv_vectors``,
  all zero where none were given) weighted by the point's barycentric
  weights, each 1 + (A . B) / (B . B) with A from the corner to the point
  and B the corner's height vector towards the opposite side.
* **bicubic_patch** (bezier.cpp): the patch's parameters (u, v) at the hit,
  from its corners' on the triangle POV-Ray cut it into, then (v, u) taken
  bilinearly across its four ``uv_vectors`` (by default <0,0> <1,0> <1,1> <0,1>).
* **parametric** (fpmetric.cpp): the (u, v) its search ended on, the low
  corner of the last piece of the rectangle it halved (the hit's part names
  that piece: ``path_piece``).
* **every other shape** (objects.cpp's default, a lone triangle too): the
  world point's x and y.

The
kernels name a shape, not where it is: a declared shape placed several
times is found, per hit, in the placement whose surface the ray crosses
there, and so is the shape hit among those of an intersection, difference,
merge or clipped object (which the kernels report as one).
"""
from __future__ import annotations

import numpy as np

from .csg import CSG, Difference, Intersection, Merge, Union
from .clip import Bounded, Clipped
from .instance import Instance
from .node import Node
from .shapes.bicubic_patch import BicubicPatch, pieces
from .shapes.base import Primitive
from .shapes.box import Box
from .shapes.lathe import Lathe
from .shapes.mesh import Mesh, P1, P3
from .shapes.ovus import Ovus
from .compiled.kernels.parametric import path_piece
from .shapes.parametric import Parametric
from .shapes.sor import Sor
from .shapes.sphere import Sphere
from .shapes.splines import unpack
from .shapes.torus import Torus
from .transform import IDENTITY
from .uv_mapping import NO_SURFACE, composite_uses_uv, texture_uses_uv, uses_uv

EPSILON = 1e-10         # POV-Ray's: a point this close to the sphere's axis is at a pole
TWO_PI = 2.0 * np.pi


# -- the formulas, in the shape's own space ------------------------------------------------

def _around_y(x, z, r2) -> np.ndarray:
    """The angle around y from +x, as a fraction of a turn (0 where ``r2``, the squared distance
    from the axis as the shape measures it, is at most EPSILON)."""
    r = np.sqrt(x * x + z * z)
    with np.errstate(invalid="ignore", divide="ignore"):
        theta = np.arccos(np.clip(x / np.where(r > 0, r, 1.0), -1.0, 1.0))
    theta = np.where(z < 0.0, TWO_PI - theta, theta)
    theta = np.where(z == 0.0, np.where(x > 0, 0.0, np.pi), theta)
    return np.where(r2 > EPSILON, theta / TWO_PI, 0.0)


def sphere_uv(p) -> np.ndarray:
    """(N, 2) uv of points ``p`` (N, 3) relative to a sphere's centre (any radius)."""
    p = np.asarray(p, np.float64)
    length = np.linalg.norm(p, axis=1)
    unit = p / np.where(length > 0, length, 1.0)[:, None]
    x, y, z = unit.T
    v = 0.5 + np.arcsin(np.clip(y, -1.0, 1.0)) / np.pi
    uv = np.column_stack([_around_y(x, z, x * x + z * z), v])
    return np.where((length == 0.0)[:, None], 0.0, uv)     # POV-Ray leaves the result unset there


def box_uv(p, lo, hi) -> np.ndarray:
    """(N, 2) uv of points ``p`` (N, 3) on the box ``lo``..``hi``: a cube map by the face each is on."""
    p = np.asarray(p, np.float64)
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    # the face hit: the nearest of the six planes
    gaps = np.concatenate([np.abs(p - lo), np.abs(hi - p)], axis=1)
    face = np.argmin(gaps, axis=1)          # 0..2: the low x, y, z faces; 3..5: the high ones
    x, y, z = ((p - lo) / (hi - lo)).T
    third = 1.0 / 3.0
    u = np.select([face == 0, face == 3, face == 1, face == 4, face == 2, face == 5],
                  [z / 4.0, 0.75 - z / 4.0, 0.25 + x / 4.0, 0.25 + x / 4.0, 1.0 - x / 4.0, 0.25 + x / 4.0])
    v = np.select([face == 0, face == 3, face == 1, face == 4, face == 2, face == 5],
                  [third + y / 3.0, third + y / 3.0, z / 3.0, 1.0 - z / 3.0, third + y / 3.0, third + y / 3.0])
    return np.column_stack([u, v])


def sor_uv(p, part, heights, base_r2: float, cap_r2: float) -> np.ndarray:
    """(N, 2) uv of points ``p`` (N, 3) on a sor's ``part`` (0 the base, 1 the cap, 2 + j segment j),
    its segments spanning ``heights`` (n, 2)."""
    x, y, z = np.asarray(p, np.float64).T
    heights = np.asarray(heights, np.float64).reshape(-1, 2)
    n = len(heights)
    j = np.clip(part - 2, 0, n - 1)
    y1, y2 = heights[j, 0], heights[j, 1]
    r = np.sqrt(x * x + z * z)
    with np.errstate(invalid="ignore", divide="ignore"):
        v = np.select([part == 0, part == 1],
                      [r / np.sqrt(base_r2) - 1.0, 2.0 - r / np.sqrt(cap_r2)], ((y - y1) / (y2 - y1) + j) / n)
    return np.column_stack([_around_y(x, z, x * x + z * z), v])


def lathe_uv(p, segment, w, count: int) -> np.ndarray:
    """(N, 2) uv of points ``p`` (N, 3) on a lathe of ``count`` segments, on ``segment`` at parameter ``w``."""
    x, _, z = np.asarray(p, np.float64).T
    return np.column_stack([_around_y(x, z, x * x + z * z), np.minimum((w + segment) / count, 1.0)])


def torus_uv(p, major: float) -> np.ndarray:
    """(N, 2) uv of points ``p`` (N, 3) on a torus of major radius ``major`` around y."""
    x, y, z = np.asarray(p, np.float64).T
    u = 1.0 - (np.arctan2(z, x) + np.pi) / TWO_PI
    v = (np.arctan2(y, np.sqrt(x * x + z * z) - major) + np.pi) / TWO_PI
    return np.column_stack([u, v])


def _corner_weight(p, corner, towards, across_from):
    """POV-Ray's weight of one corner: 1 + (A . B) / (B . B), A from ``corner`` to ``p``, B the
    height vector from the opposite side (``across_from`` -> ``towards``) to the corner."""
    side = towards - across_from            # the opposite side
    adjacent = towards - corner
    b = side * (np.einsum("ij,ij->i", adjacent, side) / np.einsum("ij,ij->i", side, side))[:, None] - adjacent
    a = p - corner
    return 1.0 + np.einsum("ij,ij->i", a, b) / np.einsum("ij,ij->i", b, b)


def triangle_uv(p, corners, uv) -> np.ndarray:
    """(N, 2) uv of points ``p`` (N, 3) on triangles ``corners`` (N, 3, 3) with corner uv ``uv`` (N, 3, 2)."""
    return np.einsum("nc,ncj->nj", corner_weights(p, corners), uv)


PATCH_CORNERS_UV = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))     # POV-Ray's default uv_vectors


def patch_uv(parameters, corners_uv=PATCH_CORNERS_UV) -> np.ndarray:
    """(N, 2): a bicubic_patch's parameters (u, v) (N, 2) mapped as POV-Ray maps them (its
    Compute_Texture_UV of (v, u)) across the four ``corners_uv``."""
    st = np.asarray(corners_uv, np.float64).reshape(4, 2)
    s, t = parameters[:, 1:2], parameters[:, 0:1]
    low = st[0] + s * (st[1] - st[0])
    high = st[3] + s * (st[2] - st[3])
    return low + t * (high - low)


def parametric_uv(shape, paths) -> np.ndarray:
    """(N, 2): POV-Ray's uv of parametric hits, the low corner (u, v) of the piece ``paths`` name."""
    par = shape.table()[0]
    out = np.empty((len(paths), 2))
    for path in np.unique(paths):
        u_low, _, v_low, _ = path_piece(par, 0, int(path))
        out[paths == path] = (u_low, v_low)
    return out


def default_uv(p_world) -> np.ndarray:
    """(N, 2): the world point's x and y (POV-Ray's uv for shapes without their own)."""
    return np.asarray(p_world, np.float64)[:, :2].copy()


# -- which shape, where ------------------------------------------------------------------------

def _has_own_uv(node) -> bool:
    return (type(node) in (Sphere, Box, Torus, Ovus, Sor, Lathe, Parametric) or isinstance(node, BicubicPatch)
            or (isinstance(node, Mesh) and getattr(node, "face_uv", None) is not None))


def _uv_shapes_below(node) -> list:
    """The shapes with uv of their own in ``node``'s tree."""
    found, stack, seen = [], [node], set()
    while stack:
        n = stack.pop()
        if id(n) in seen:
            continue
        seen.add(id(n))
        if _has_own_uv(n):
            found.append(n)
        stack.extend(n.children())
    return found


def check_uv_mapping(scene):
    """Refuses (ValueError) a uv-mapped texture where povc cannot find POV-Ray's uv (``_refuse_unknown``),
    and a uv-mapped sky sphere (POV-Ray's error: it has no surface)."""
    sky = getattr(scene, "sky_sphere", None)
    if sky is not None and any(uses_uv(p) for p in sky.pigments):
        raise ValueError(NO_SURFACE)
    stack = [(obj, False) for obj in scene.objects]
    seen = set()
    while stack:
        node, mapped = stack.pop()
        if node.texture is not None:
            mapped = any(texture_uses_uv(t) for t in node.texture.plain()) or composite_uses_uv(node.texture)
        if (id(node), mapped) in seen:
            continue
        seen.add((id(node), mapped))
        if mapped:
            _refuse_unknown(node)
        stack.extend((child, mapped) for child in node.children())


def _refuse_unknown(node):
    """Refuses uv_mapping where povc cannot find POV-Ray's uv: a CSG the kernels report as one
    shape, with shapes of uv of their own inside, whose surfaces cannot all be crossed again."""
    if _reported_whole(node) and _uv_shapes_below(node):
        for shape, _ in _surface_shapes(node):
            if not isinstance(shape, Primitive):
                raise ValueError(f"uv_mapping on {_csg_name(node)} with a {_name(shape)} in it is not supported yet")


def _reported_whole(node) -> bool:
    """Whether hits on ``node``'s surface may name ``node`` rather than the shape hit (a CSG the
    kernels trace as one row: intersection, difference, merge, clipped and bounded objects; not the
    point-tested ones of tracer/point_csg.py, of their own classes, which numpy traces, naming the
    shapes hit)."""
    flattened = isinstance(node, Union) or (type(node) is Bounded and type(node.target) is Union)
    return type(node) in (Merge, Intersection, Difference, Clipped, Bounded) and not flattened


def _surface_shapes(node) -> list:
    """The shapes whose surfaces make ``node``'s (a clip's or a bound's do not), each with the
    transform from its space to ``node``'s own space."""
    out, stack = [], [(child, IDENTITY) for child in _surface_children(node)]
    while stack:
        n, parent = stack.pop()
        here = n.transform.then(parent) if n.transform is not IDENTITY else parent
        children = _surface_children(n)
        if children is None:
            out.append((n, here))
        else:
            stack.extend((child, here) for child in children)
    return out


def _surface_children(node):
    """The nodes whose surfaces make ``node``'s, or None for a shape."""
    if isinstance(node, (Clipped, Bounded)):
        return [node.target]
    if isinstance(node, (CSG, Instance)):
        return node.children()
    return None


def _nearest_surface(options, origin, direction, point) -> np.ndarray:
    """Which of the (shape, world transform) ``options`` each hit is on: the one whose surface the
    ray crosses nearest the hit (the only one, where there is one)."""
    if len(options) == 1:
        return np.zeros(len(point), np.int64)
    miss = np.empty((len(options), len(point)))
    for k, (shape, w) in enumerate(options):
        o, d = w.inverse_point(origin), w.inverse_vector(direction)
        t, _, _ = shape.crossings(o, d)
        t_hit = np.einsum("ij,ij->i", w.inverse_point(point) - o, d) / np.einsum("ij,ij->i", d, d)
        miss[k] = np.min(np.abs(np.where(np.isfinite(t), t, np.inf) - t_hit[:, None]), axis=1, initial=np.inf)
    return np.argmin(miss, axis=0)


def _name(node) -> str:
    return getattr(node, "keyword", "") or type(node).__name__.lower()


class UVCoordinates:
    """Where each shape of a scene is (by leaf id, every placement), to find the uv of hits on it.

    (The scene was checked when it was read: ``check_uv_mapping``.)
    """

    def __init__(self, objects):
        self.node = {}          # leaf id -> node
        self.placements = {}    # leaf id -> its world transforms (one per distinct placement)
        known = set()           # (leaf id, world matrix) met already
        stack = [(obj, IDENTITY) for obj in objects]
        while stack:
            node, parent = stack.pop()
            world = node.transform.then(parent) if node.transform is not IDENTITY else parent
            key = node.leaf_id
            self.node[key] = node
            placed = (key, world.matrix.tobytes())
            if placed in known:
                continue            # (its subtree was walked in this placement already)
            known.add(placed)
            self.placements.setdefault(key, []).append(world)
            stack.extend((child, world) for child in node.children())
        self._mesh_uv = {}
        self._options = {}      # leaf id -> the surfaces a hit on it may be on (``_surfaces``)

    def uv(self, leaf, origin, direction, point) -> np.ndarray:
        """(N, 2) uv of hits at world ``point`` on the shapes ``leaf`` of rays from ``origin`` along ``direction``."""
        out = default_uv(point)
        for key in np.unique(leaf):
            node = self.node.get(int(key))
            if node is not None and int(key) not in self._options:
                self._options[int(key)] = self._surfaces(node, self.placements[int(key)])
            options = self._options.get(int(key), [])
            if not options:
                continue
            rows = np.nonzero(leaf == key)[0]
            pick = _nearest_surface(options, origin[rows], direction[rows], point[rows])
            for k, (shape, world) in enumerate(options):
                at = rows[pick == k]
                if len(at) and _has_own_uv(shape):
                    out[at] = self._shape_uv(shape, world, point[at], origin[at], direction[at])
        return out

    @staticmethod
    def _surfaces(node, placements) -> list:
        """The (shape, world transform) pairs a hit reported on ``node`` may be on: the shape in each
        of its placements, or the shapes inside a CSG the kernels report as one (none where every
        one takes the default uv)."""
        if _has_own_uv(node):
            return [(node, w) for w in placements]
        if not _reported_whole(node) or not _uv_shapes_below(node):
            return []
        return [(shape, inner.then(w)) for w in placements for shape, inner in _surface_shapes(node)]

    def _shape_uv(self, shape, w, point, origin, direction) -> np.ndarray:
        """uv of world points on ``shape`` placed by ``w``."""
        p = w.inverse_point(point)
        if type(shape) is Sphere:
            return sphere_uv(p)
        if type(shape) is Box:
            return box_uv(p, shape.lo, shape.hi)
        if type(shape) is Torus:
            return torus_uv(p, shape.major)
        if type(shape) is Ovus:
            return sphere_uv(p - (0.0, shape.top / 2.0, 0.0))
        if type(shape) is Lathe:
            segment, along = unpack(_part_at(shape, w, p, origin, direction))
            return lathe_uv(p, segment, along, len(shape.segments))
        if type(shape) is Parametric:
            return parametric_uv(shape, _part_at(shape, w, p, origin, direction))
        if type(shape) is Sor:
            heights = [(s[4], s[5]) for s in shape.segments]
            return sor_uv(p, _part_at(shape, w, p, origin, direction), heights, shape.base_r2, shape.cap_r2)
        return self._on_mesh(shape, w, p, origin, direction)

    def _on_mesh(self, mesh, world, p, origin, direction):
        """uv of mesh points ``p`` (its space), on the triangles they are on."""
        corners, uv = self._triangles(mesh)
        j = _part_at(mesh, world, p, origin, direction)
        if isinstance(mesh, BicubicPatch):
            return patch_uv(triangle_uv(p, corners[j], uv[j]), getattr(mesh, "uv_vectors", None) or PATCH_CORNERS_UV)
        return triangle_uv(p, corners[j], uv[j])

    def _triangles(self, mesh):
        """The mesh's triangles in its own order (the kernels'): their corners (n, 3, 3) and corner uv
        (n, 3, 2), matched to the triangles as written (``mesh.face_uv``, by their vertices)."""
        cached = self._mesh_uv.get(id(mesh))
        if cached is None and isinstance(mesh, BicubicPatch):
            cached = self._mesh_uv[id(mesh)] = _patch_triangles(mesh)
        if cached is None:
            table = mesh._table[:, P1:P3 + 1].astype(np.int64)
            face, corner = written_faces(mesh)
            face_uv = np.asarray(mesh.face_uv, np.float64)
            uv = np.where((face >= 0)[:, None, None], face_uv[np.maximum(face, 0)[:, None], corner], 0.0)
            cached = self._mesh_uv[id(mesh)] = (mesh.vertices[table], uv)
        return cached

    def mesh_corners(self, leaf, origin, direction, point) -> np.ndarray:
        """(N, 4) for hits at world ``point`` on the shapes ``leaf`` (rays from ``origin`` along
        ``direction``): the mesh triangle hit, as its index among the faces as written (-1 off a
        mesh), and the weights of its three corners there in their written order (POV-Ray's
        barycentric weights, as for its uv and its interpolated vertex textures)."""
        out = np.zeros((len(point), 4))
        out[:, 0] = -1.0
        for key in np.unique(leaf):
            node = self.node.get(int(key))
            if not isinstance(node, Mesh) or isinstance(node, BicubicPatch):
                continue
            rows = np.nonzero(leaf == key)[0]
            pick = _nearest_surface([(node, w) for w in self.placements[int(key)]], origin[rows], direction[rows],
                                    point[rows])
            face, corner = written_faces(node)
            vertices = node.vertices[node._table[:, P1:P3 + 1].astype(np.int64)]
            for k, world in enumerate(self.placements[int(key)]):
                at = rows[pick == k]
                if not len(at):
                    continue
                p = world.inverse_point(point[at])
                j = _part_at(node, world, p, origin[at], direction[at])
                weights = corner_weights(p, vertices[j])
                out[at, 0] = face[j]
                out[at[:, None], 1 + corner[j]] = weights
        return out


def corner_weights(p, corners) -> np.ndarray:
    """(N, 3): POV-Ray's weights of the corners ``corners`` (N, 3, 3) of triangles at points ``p`` on them."""
    c1, c2, c3 = corners[:, 0], corners[:, 1], corners[:, 2]
    return np.column_stack([_corner_weight(p, c1, c3, c2), _corner_weight(p, c2, c3, c1), _corner_weight(p, c3, c2, c1)])


def written_faces(mesh):
    """(face (n,), corner (n, 3)): for each of a mesh's triangles in its own order (the kernels'), the
    face it is among those written (``mesh.face_vertices``, found by its vertices; -1 if none) and
    which written corner each of its corners is."""
    table = mesh._table[:, P1:P3 + 1].astype(np.int64)
    written = np.asarray(mesh.face_vertices, np.int64)
    by_vertices = {tuple(sorted(f)): k for k, f in enumerate(written.tolist())}
    face = np.full(len(table), -1, np.int64)
    corner = np.tile(np.arange(3), (len(table), 1))
    for row, corners in enumerate(table.tolist()):
        k = by_vertices.get(tuple(sorted(corners)))
        if k is not None:
            face[row] = k
            corner[row] = [written[k].tolist().index(vertex) for vertex in corners]
    return face, corner


def _patch_triangles(patch):
    """A bicubic_patch's triangles in the kernels' order: their corners (n, 3, 3) and the patch's
    parameters (u, v) at them (n, 3, 2), found by the corners of the pieces POV-Ray cuts it into."""
    piece, bounds = pieces(patch.points, patch.u_steps, patch.v_steps, patch.flat)
    at = {}             # the triangle's corners (sorted) -> each corner's parameters
    for k in range(len(piece)):
        u0, u1, v0, v1 = bounds[k]
        c = {(0, 0): (u0, v0), (0, 3): (u0, v1), (3, 3): (u1, v1), (3, 0): (u1, v0)}
        for three in (((0, 0), (0, 3), (3, 3)), ((0, 0), (3, 3), (3, 0))):
            points = [tuple(piece[k][i, j]) for i, j in three]
            at[tuple(sorted(points))] = dict(zip(points, (c[i] for i in three)))
    corners = patch.vertices[patch._table[:, P1:P3 + 1].astype(np.int64)]
    uv = np.zeros((len(corners), 3, 2))
    for row, three in enumerate(corners):
        points = [tuple(q) for q in three]
        known = at.get(tuple(sorted(points)))
        if known is not None:
            uv[row] = [known[q] for q in points]
    return corners, uv


def _part_at(shape, world, p, origin, direction) -> np.ndarray:
    """Which part of ``shape`` (a mesh's triangle, a sor's segment) each of its points ``p`` (its
    space) is on: the part of the crossing nearest it along the ray from world ``origin``."""
    o, d = world.inverse_point(origin), world.inverse_vector(direction)
    t, _, part = shape.crossings(o, d)
    t_hit = np.einsum("ij,ij->i", p - o, d) / np.einsum("ij,ij->i", d, d)
    k = np.argmin(np.abs(np.where(np.isfinite(t), t, np.inf) - t_hit[:, None]), axis=1)
    return part[np.arange(len(p)), k]


def _csg_name(node) -> str:
    if isinstance(node, Clipped):
        return "a clipped object"
    if isinstance(node, Bounded):
        return "a bounded object"
    return type(node).__name__.lower()


def hit_uv(ps, leaf, origin, direction, point, tex):
    """(N, 2) uv of hits (world ``point`` on shapes ``leaf``, rays from ``origin`` along ``direction``)
    whose textures ``tex`` ask for it (``ps.uv_textures``; zero elsewhere); None in a scene without uv_mapping."""
    if ps.uv is None:
        return None
    out = np.zeros((len(point), 2))
    rows = np.nonzero(ps.uv_textures[tex])[0]
    if len(rows):
        out[rows] = ps.uv.uv(leaf[rows], origin[rows], direction[rows], point[rows])
    return out
