"""mesh, mesh2, triangle, smooth_triangle: surfaces of triangles, each mesh with its own hierarchy.

A mesh is one primitive: its triangles, vertices and normals live in the
overflow rows of its row of ``par`` (``base.more``), with a bounding
hierarchy over its triangles built once, when the mesh is made.  A declared
mesh placed many times is one set of rows that every placement's row points
at (``tracer/flat.py`` shares overflow rows between rows of the same shape),
so placements cost a row each, not a copy of the triangles: instancing by
transforming rays, as the course notes teach it.

**A triangle** is POV-Ray's (triangle.cpp, mesh.cpp): the plane n . p + D = 0
of its normal n = (P3 - P1) x (P2 - P1) / |...| is crossed at
t = -(D + n . o) / (n . d) (rays within 1e-10 of parallel miss), and the point
is inside when it lies on the inner side of the three edges, tested in the
plane of the two axes other than n's dominant one.  The vertices are ordered
(P1 and P2 swapped) so that "inner" is the same side for every triangle.

**A smooth triangle** blends its three vertex normals: u, the point's
distance from the edge P2 P3 as a fraction of P1's (``perp`` is that edge's
inward normal scaled by 1 / P1's distance), and v, where the point lies
along the edge, measured on the axis where P3 - P2 is longest:
n = N1 + u (N2 - N1 + v (N3 - N2)).

**Along a ray** the mesh's hierarchy is walked nearer child first; the
nearest crossing at a distance of at least 1e-6 (of the ray normalised in
the mesh's space, as POV-Ray measures) is the hit, and its part is the
triangle's index.  For CSG, every crossing of the line is listed (the
nearest ``MAX_CROSSINGS``): a mesh with an ``inside_vector`` is a solid whose
surface the ray crosses once per triangle; one without has no inside, each
crossing entering and leaving at once (as a disc does).

POV-Ray keeps a mesh's vertices and normals in single precision and a lone
triangle's in double: so does povc (``Mesh(precision=...)``).  A mesh's
triangle is tested only where the ray passes the box POV-Ray's tree keeps for
it, in single precision too (its lower corner and lengths rounded to floats,
bbox.cpp's slab test on them): a ray straight along an axis through an edge
two triangles share, on a coordinate a float does not hold, misses both
(the corner of one rounds past the ray, the far side of the other short of it).
"""
from __future__ import annotations

import math

import numpy as np

from .. import box_hierarchy
from ..compiled.jit import kernel
from .base import INF, MAX_CROSSINGS, Primitive, box_entry, insert_nearest, inverse_direction, more, thin_crossing

EPSILON = 1e-10             # parallel rays, and the smallest blend u (POV-Ray's)
DEPTH_TOLERANCE = 1e-6      # the nearest hit, along the ray normalised in the mesh's space
MAX_DISTANCE = 1e7          # the farthest hit (POV-Ray's MAX_DISTANCE)
LEAF_SIZE = 4               # triangles per leaf of the hierarchy
STACK = 64                  # the walk's stack: deeper hierarchies are rebuilt by the median alone
SAH_LIMIT = 4096            # the surface area heuristic below this many triangles, the median above

# the row: counts, where each table starts in the overflow numbers, and the inside vector
TRIANGLES, NODES, NODE_AT, TRIANGLE_AT, VERTEX_AT, NORMAL_AT, INSIDE, IX, IY, IZ = range(10)
# a node of the hierarchy: its box, its children (a leaf: its first triangle, and a count), the split axis
LO_X, LO_Y, LO_Z, HI_X, HI_Y, HI_Z, LEFT, RIGHT, COUNT, AXIS = range(10)
NODE = 10
# a triangle: its vertices' and vertex normals' indices, its plane, dominant axis, and the blend's perp and axis
# and the box POV-Ray's tree keeps for it (single precision: lower corner, lengths, their sum)
(P1, P2, P3, N1, N2, N3, NORMAL_X, NORMAL_Y, NORMAL_Z, DISTANCE, DOMINANT, V_AXIS, PERP_X, PERP_Y, PERP_Z,
 SMOOTH, BOX_X, BOX_Y, BOX_Z, LENGTH_X, LENGTH_Y, LENGTH_Z, TOP_X, TOP_Y, TOP_Z) = range(25)
TRIANGLE = 25
UNBOXED = 1e30              # a lone triangle's box: POV-Ray tests none of its own


# -- kernels ----------------------------------------------------------------------------------

@kernel(inline=True)
def tri(par, i, j, k):
    """Field k of triangle j."""
    return more(par, i, np.int64(par[i, TRIANGLE_AT]) + j * TRIANGLE + k)


@kernel(inline=True)
def node(par, i, j, k):
    """Field k of node j of the hierarchy."""
    return more(par, i, np.int64(par[i, NODE_AT]) + j * NODE + k)


@kernel(inline=True)
def vertex(par, i, v, a):
    """Coordinate a of vertex v."""
    return more(par, i, np.int64(par[i, VERTEX_AT]) + 3 * v + a)


@kernel(inline=True)
def vertex_normal(par, i, v, a):
    """Component a of vertex normal v."""
    return more(par, i, np.int64(par[i, NORMAL_AT]) + 3 * v + a)


@kernel(inline=True)
def edge_outside(par, i, pa, pb, a, b, s, t):
    """Whether the point (s, t) of the projection on axes a, b lies outside the edge from vertex pa to pb."""
    ba, bb = vertex(par, i, pb, a), vertex(par, i, pb, b)
    return (ba - s) * (bb - vertex(par, i, pa, b)) < (bb - t) * (ba - vertex(par, i, pa, a))


@kernel(inline=True)
def triangle_depth(par, i, j, ox, oy, oz, ux, uy, uz):
    """Where the ray o + depth u (u of unit length) crosses triangle j, inf if it does not."""
    nx, ny, nz = tri(par, i, j, NORMAL_X), tri(par, i, j, NORMAL_Y), tri(par, i, j, NORMAL_Z)
    facing = nx * ux + ny * uy + nz * uz
    if abs(facing) < EPSILON:
        return INF
    depth = -(tri(par, i, j, DISTANCE) + nx * ox + ny * oy + nz * oz) / facing
    dominant = tri(par, i, j, DOMINANT)
    if dominant == 0:
        a, b, s, t = 1, 2, oy + depth * uy, oz + depth * uz
    elif dominant == 1:
        a, b, s, t = 0, 2, ox + depth * ux, oz + depth * uz
    else:
        a, b, s, t = 0, 1, ox + depth * ux, oy + depth * uy
    p1, p2, p3 = np.int64(tri(par, i, j, P1)), np.int64(tri(par, i, j, P2)), np.int64(tri(par, i, j, P3))
    if (edge_outside(par, i, p1, p2, a, b, s, t) or edge_outside(par, i, p2, p3, a, b, s, t)
            or edge_outside(par, i, p3, p1, a, b, s, t)):
        return INF
    return depth


@kernel(inline=True)
def in_box(par, i, j, ox, oy, oz, ux, uy, uz):
    """Whether the line o + s u passes triangle j's single-precision box as bbox.cpp's slab test
    decides it (its checks of boxes behind the origin left out: the depths decide those)."""
    low, high = -INF, INF
    for a in range(3):
        o = ox if a == 0 else (oy if a == 1 else oz)
        u = ux if a == 0 else (uy if a == 1 else uz)
        corner, length = tri(par, i, j, BOX_X + a), tri(par, i, j, LENGTH_X + a)
        if u == 0.0:
            if o < corner or o > tri(par, i, j, TOP_X + a):
                return False
            continue
        den = 1.0 / u
        if u > 0.0:
            near = (corner - o) * den
            far = near + length * den
        else:
            far = (corner - o) * den
            near = far + length * den
        if near > low:
            low = near
        if far < high:
            high = far
        if low > high:
            return False
    return True


@kernel(inline=True)
def node_entry(par, i, j, ox, oy, oz, ix, iy, iz):
    """(entry, exit) of the line o + s u through node j's box (ix.. the inverse of u)."""
    return box_entry(ox, oy, oz, ix, iy, iz, node(par, i, j, LO_X), node(par, i, j, LO_Y), node(par, i, j, LO_Z),
                     node(par, i, j, HI_X), node(par, i, j, HI_Y), node(par, i, j, HI_Z))


@kernel(inline=True)
def unit_ray(dx, dy, dz):
    """(|d|, d / |d|, and the slab test's inverse of it): the ray as POV-Ray's mesh measures it."""
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx / length, dy / length, dz / length
    return length, ux, uy, uz, inverse_direction(ux), inverse_direction(uy), inverse_direction(uz)


@kernel
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    """The nearest crossing in (tmin, tmax) at least DEPTH_TOLERANCE along: (t, its triangle)."""
    if dx == 0.0 and dy == 0.0 and dz == 0.0:
        return INF, 0
    length, ux, uy, uz, ix, iy, iz = unit_ray(dx, dy, dz)
    best, part = tmax, 0
    stack = np.empty(STACK, np.int64)
    stack[0], top = 0, 1
    while top > 0:
        top -= 1
        j = stack[top]
        enter, leave = node_entry(par, i, j, ox, oy, oz, ix, iy, iz)
        if not (enter <= leave and leave >= DEPTH_TOLERANCE and leave > tmin * length and enter <= best * length):
            continue
        count = np.int64(node(par, i, j, COUNT))
        if count > 0:
            start = np.int64(node(par, i, j, LEFT))
            for k in range(start, start + count):
                if not in_box(par, i, k, ox, oy, oz, ux, uy, uz):
                    continue
                depth = triangle_depth(par, i, k, ox, oy, oz, ux, uy, uz)
                if depth >= DEPTH_TOLERANCE and depth <= MAX_DISTANCE:
                    t = depth / length
                    if t > tmin and t < best:
                        best, part = t, k
            continue
        axis = np.int64(node(par, i, j, AXIS))
        toward = ux if axis == 0 else (uy if axis == 1 else uz)
        near, far = np.int64(node(par, i, j, LEFT)), np.int64(node(par, i, j, RIGHT))
        if toward < 0:
            near, far = far, near
        stack[top], stack[top + 1] = far, near
        top += 2
    if best < tmax:
        return best, part
    return INF, 0


@kernel
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Every crossing of the whole line (the nearest len(ts)), sorted; a mesh without an inside
    vector enters and leaves at each."""
    if dx == 0.0 and dy == 0.0 and dz == 0.0:
        return 0, False
    length, ux, uy, uz, ix, iy, iz = unit_ray(dx, dy, dz)
    solid = par[i, INSIDE] != 0.0
    n = 0
    stack = np.empty(STACK, np.int64)
    stack[0], top = 0, 1
    while top > 0:
        top -= 1
        j = stack[top]
        enter, leave = node_entry(par, i, j, ox, oy, oz, ix, iy, iz)
        if not enter <= leave:
            continue
        count = np.int64(node(par, i, j, COUNT))
        if count > 0:
            start = np.int64(node(par, i, j, LEFT))
            for k in range(start, start + count):
                if not in_box(par, i, k, ox, oy, oz, ux, uy, uz):
                    continue
                depth = triangle_depth(par, i, k, ox, oy, oz, ux, uy, uz)
                if abs(depth) <= MAX_DISTANCE:
                    if solid:
                        n = insert_nearest(ts, parts, n, depth / length, k)
                    else:
                        n = thin_crossing(ts, parts, n, depth / length, k)
            continue
        stack[top], stack[top + 1] = np.int64(node(par, i, j, RIGHT)), np.int64(node(par, i, j, LEFT))
        top += 2
    return n, False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    """Triangle ``part``'s normal at p: its plane's, or its vertex normals blended."""
    j = part
    if tri(par, i, j, SMOOTH) == 0.0:
        return tri(par, i, j, NORMAL_X), tri(par, i, j, NORMAL_Y), tri(par, i, j, NORMAL_Z)
    p1, p2, p3 = np.int64(tri(par, i, j, P1)), np.int64(tri(par, i, j, P2)), np.int64(tri(par, i, j, P3))
    n1, n2, n3 = np.int64(tri(par, i, j, N1)), np.int64(tri(par, i, j, N2)), np.int64(tri(par, i, j, N3))
    ex, ey, ez = px - vertex(par, i, p1, 0), py - vertex(par, i, p1, 1), pz - vertex(par, i, p1, 2)
    u = ex * tri(par, i, j, PERP_X) + ey * tri(par, i, j, PERP_Y) + ez * tri(par, i, j, PERP_Z)
    if u < EPSILON:
        return vertex_normal(par, i, n1, 0), vertex_normal(par, i, n1, 1), vertex_normal(par, i, n1, 2)
    a = np.int64(tri(par, i, j, V_AXIS))
    e = ex if a == 0 else (ey if a == 1 else ez)
    k1, k2, k3 = vertex(par, i, p1, a), vertex(par, i, p2, a), vertex(par, i, p3, a)
    v = (e / u + k1 - k2) / (k3 - k2)
    return (blend(par, i, n1, n2, n3, 0, u, v), blend(par, i, n1, n2, n3, 1, u, v),
            blend(par, i, n1, n2, n3, 2, u, v))


@kernel(inline=True)
def blend(par, i, n1, n2, n3, c, u, v):
    """Component c of vertex normals n1, n2, n3 blended at (u, v): N1 + u (N2 - N1 + v (N3 - N2))."""
    a1, a2, a3 = vertex_normal(par, i, n1, c), vertex_normal(par, i, n2, c), vertex_normal(par, i, n3, c)
    return a1 + u * (a2 - a1 + v * (a3 - a2))


# -- making a mesh -------------------------------------------------------------------------------

def _dominant(x, y, z):
    """POV-Ray's max3_coordinate: the axis of the largest of three (ties to the later axis)."""
    return np.where(x > y, np.where(x > z, 0, 2), np.where(y > z, 1, 2))


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _planes(p1, p2, p3):
    """(normal, distance, dominant axis, swap) of triangles p1, p2, p3 (n, 3) as POV-Ray sets them up."""
    normal = np.cross(p3 - p1, p2 - p1)
    with np.errstate(invalid="ignore", divide="ignore"):
        normal = _unit(normal)
    distance = -np.einsum("ij,ij->i", normal, p1)
    a = np.abs(normal)
    dominant = _dominant(a[:, 0], a[:, 1], a[:, 2])
    # the two axes of the projection
    first_axis = np.where(dominant == 0, 1, 0)
    second_axis = np.where(dominant == 2, 1, 2)
    k = np.arange(len(p1))
    s2, t2 = p2[k, first_axis], p2[k, second_axis]
    swap = (s2 - p3[k, first_axis]) * (t2 - p1[k, second_axis]) < (t2 - p3[k, second_axis]) * (s2 - p1[k, first_axis])
    return normal, distance, dominant, swap


def _perp(p1, p2, p3):
    """(perp, v axis) of the smooth blend: P2 P3's inward normal over P1's distance, P3 - P2's longest axis."""
    a = np.abs(p3 - p2)
    v_axis = _dominant(a[:, 0], a[:, 1], a[:, 2])
    along = _unit(p2 - p3)
    to_p1 = p1 - p3
    with np.errstate(invalid="ignore", divide="ignore"):
        perp = _unit(along * np.einsum("ij,ij->i", to_p1, along)[:, None] - to_p1)
        perp = perp / -np.einsum("ij,ij->i", to_p1, perp)[:, None]
    return np.nan_to_num(perp), v_axis


class Mesh(Primitive):
    """Triangles over shared vertices: ``faces`` (n, 3) index ``vertices``; ``normal_faces`` (n, 3)
    index ``normals`` for smooth triangles (-1: a flat one).

    ``exact`` are the vertices the triangles' planes are computed from (POV-Ray's mesh sets them up
    from the double-precision points it read, and keeps the rounded ``vertices``); ``inside`` the
    inside vector, or None for a surface without inside.
    """
    keyword = "mesh"

    def __init__(self, vertices, faces, normals=None, normal_faces=None, *, exact=None, inside=None, **kw):
        super().__init__(**kw)
        self.set_triangles(vertices, faces, normals, normal_faces, exact=exact, inside=inside)

    @property
    def has_inside(self) -> bool:
        """A mesh is a solid only with an inside_vector (POV-Ray's inside test is false without)."""
        return self.inside is not None

    def set_triangles(self, vertices, faces, normals=None, normal_faces=None, *, exact=None, inside=None):
        """(Re)make the triangles' tables and hierarchy (a bicubic_patch remakes them when moved)."""
        vertices = np.asarray(vertices, np.float64).reshape(-1, 3)
        faces = np.asarray(faces, np.int64).reshape(-1, 3)
        exact = vertices if exact is None else np.asarray(exact, np.float64).reshape(-1, 3)
        normals = np.zeros((0, 3)) if normals is None else np.asarray(normals, np.float64).reshape(-1, 3)
        normal_faces = (np.full(faces.shape, -1, np.int64) if normal_faces is None
                        else np.asarray(normal_faces, np.int64).reshape(-1, 3))
        p1, p2, p3 = (exact[faces[:, k]] for k in range(3))
        plane, distance, dominant, swap = _planes(p1, p2, p3)
        kept = np.isfinite(plane).all(axis=1)          # a degenerate triangle is never hit
        faces, normal_faces = faces[kept].copy(), normal_faces[kept].copy()
        plane, distance, dominant, swap = plane[kept], distance[kept], dominant[kept], swap[kept]
        p1, p2, p3 = p1[kept], p2[kept], p3[kept]
        faces[swap, 0], faces[swap, 1] = faces[swap, 1], faces[swap, 0].copy()
        normal_faces[swap, 0], normal_faces[swap, 1] = normal_faces[swap, 1], normal_faces[swap, 0].copy()
        p1[swap], p2[swap] = p2[swap], p1[swap].copy()
        perp, v_axis = _perp(p1, p2, p3)
        self.vertices, self.normals = vertices, normals
        self.inside = None if inside is None else np.asarray(inside, float) / np.linalg.norm(inside)
        self.count = len(faces)
        if self.count == 0:
            raise ValueError("no triangles in the mesh (all of them degenerate)")
        smooth = (normal_faces >= 0).all(axis=1)
        table = np.zeros((self.count, TRIANGLE))
        table[:, P1:P3 + 1] = faces
        table[:, N1:N3 + 1] = np.where(smooth[:, None], normal_faces, 0)
        table[:, NORMAL_X:NORMAL_Z + 1] = self.rounded_normals(plane)
        table[:, DISTANCE], table[:, DOMINANT], table[:, V_AXIS] = distance, dominant, v_axis
        table[:, PERP_X:PERP_Z + 1] = perp
        table[:, SMOOTH] = smooth
        table[:, BOX_X:TOP_Z + 1] = self.triangle_boxes(vertices[faces])
        self._table, self._nodes = self._hierarchy(table)
        solid_factor = 1 if self.inside is not None else 2
        self.most_crossings = int(min(solid_factor * self.count, MAX_CROSSINGS))
        self._more = self._row = None

    def rounded_normals(self, plane):
        """The planes' normals as they are kept (a mesh keeps them in single precision)."""
        return plane

    def triangle_boxes(self, corners):
        """(lower corner, lengths, their sum) of each triangle's box (corners (n, 3, 3)) as the walk
        tests it: none for a lone triangle (POV-Ray tests no box of its own)."""
        n = len(corners)
        return np.concatenate([np.full((n, 3), -UNBOXED), np.full((n, 3), 2 * UNBOXED), np.full((n, 3), UNBOXED)],
                              axis=1)

    def _hierarchy(self, table):
        """The triangles in the order of the leaves of their hierarchy, and its nodes (NODE numbers each)."""
        corners = self.vertices[table[:, P1:P3 + 1].astype(np.int64)]
        lo, hi = corners.min(axis=1), corners.max(axis=1)
        tree = box_hierarchy.build(lo, hi, None, LEAF_SIZE, SAH_LIMIT, STACK - 1)
        k = len(tree.left)
        nodes = np.zeros((k, NODE))
        nodes[:, LO_X:LO_Z + 1], nodes[:, HI_X:HI_Z + 1] = tree.node_lo, tree.node_hi
        leaf = tree.count > 0
        nodes[:, LEFT] = np.where(leaf, tree.first, tree.left)
        nodes[:, RIGHT] = np.where(leaf, 0, tree.right)
        nodes[:, COUNT], nodes[:, AXIS] = tree.count, tree.axis
        return table[tree.order], nodes

    def parameters(self):
        inside = self.inside if self.inside is not None else (0.0, 0.0, 0.0)
        nodes, triangles = self._nodes.size, self._table.size
        return [self.count, len(self._nodes), 0, nodes, nodes + triangles, nodes + triangles + self.vertices.size,
                float(self.inside is not None), *inside]

    def more_parameters(self):
        return np.concatenate([self._nodes.ravel(), self._table.ravel(), self.vertices.ravel(),
                               self.normals.ravel()])

    def overflow_rows(self):
        if self._more is None:      # made once: placements share these rows (flat.py keys them by identity)
            self._more = super().overflow_rows()
        return self._more

    def parameter_row(self):
        if self._row is None:       # the batch path asks for it per call: a mesh's is large
            self._row = super().parameter_row()
        return self._row

    def local_bounds(self):
        lo, hi = self._nodes[0, LO_X:LO_Z + 1], self._nodes[0, HI_X:HI_Z + 1]
        pad = 1e-9 * max(float(np.max(hi - lo)), 1.0)
        return lo - pad, hi + pad


class SinglePrecisionMesh(Mesh):
    """mesh { } and mesh2 { }: vertices and normals kept in single precision, as POV-Ray keeps them
    (``exact``: mesh { } sets its triangles up from the points as read, mesh2 from the rounded ones)."""
    keyword = "mesh2"

    def __init__(self, vertices, faces, normals=None, normal_faces=None, *, exact=None, **kw):
        vertices = np.asarray(vertices, np.float64)
        stored = vertices.astype(np.float32).astype(np.float64)
        if normals is not None:
            normals = np.asarray(normals, np.float64).astype(np.float32).astype(np.float64)
        super().__init__(stored, faces, normals, normal_faces, exact=stored if exact is None else exact, **kw)

    def rounded_normals(self, plane):
        return plane.astype(np.float32).astype(np.float64)

    def triangle_boxes(self, corners):
        """POV-Ray's box of each triangle in its mesh's tree: the lower corner and the lengths rounded
        to floats, and their sum in float arithmetic (what the slab test compares a level ray with)."""
        low, high = corners.min(axis=1), corners.max(axis=1)
        corner, length = low.astype(np.float32), (high - low).astype(np.float32)
        return np.concatenate([corner, length, corner + length], axis=1).astype(np.float64)
