"""bicubic_patch { type 0|1 u_steps n v_steps m flatness f  16 control points }: a Bezier patch.

As POV-Ray traces it (bezier.cpp): the patch is cut in halves by de Casteljau's
construction, across u and v together while the depth is below both
``u_steps`` and ``v_steps``, then only across the one not yet reached, until a
piece is flat enough (every control point within ``flatness`` of the plane of
three of its corners) or both depths are reached.  Each piece is then two
triangles over its corners (P00, P03, P33) and (P00, P33, P30); a ray hits
the nearest of them, and the normal there blends, by the point's place in
the triangle, the patch's exact normals (dP/du x dP/dv) at the three corners.
Type 0 (cut per ray) and type 1 (cut once, kept as a tree) reach the same
pieces, so both are these triangles.  A patch has no inside.

POV-Ray moves a patch by moving its control points, and measures flatness
where they end up: so does povc (``BicubicPatch.transformed``).  The
triangles are crossed by the mesh's kernels (``tracer/shapes/mesh.py``):
the same planes and the same inside-ness as bezier.cpp's barycentric test,
up to rounding on their edges.
"""
from __future__ import annotations

import numpy as np

from ..transform import IDENTITY
from .mesh import Mesh

EPSILON = 1e-10             # POV-Ray's EPSILON: coincident corners
BEZIER_EPSILON = 1e-10      # degenerate normals and triangles (relative, as bezier.cpp tests them)
BINOMIAL = (1.0, 3.0, 3.0, 1.0)


def _half(a, b):
    return 0.5 * (a + b)


def _split(points, axis):
    """Halve patches ``points`` (n, 4, 4, 3) across index ``axis`` (1: u, 2: v), by de Casteljau at 1/2:
    (lower halves, upper halves)."""
    p = np.moveaxis(points, axis, 1)
    p0, p1, p2, p3 = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    a1 = _half(p0, p1)
    middle = _half(p1, p2)
    a2 = _half(a1, middle)
    b2 = _half(p2, p3)
    b1 = _half(middle, b2)
    a3 = _half(a2, b1)
    lower = np.stack([p0, a1, a2, a3], axis=1)
    upper = np.stack([a3, b1, b2, p3], axis=1)
    return np.moveaxis(lower, 1, axis), np.moveaxis(upper, 1, axis)


def _distance(a, b):
    return np.sqrt(np.sum((a - b) ** 2, axis=-1))


def flatness(points):
    """How far the control points of patches ``points`` (n, 4, 4, 3) lie from the plane of three
    corners (bezier.cpp's choice of corners), -1 where no such plane is found."""
    c00, c03, c33, c30 = points[:, 0, 0], points[:, 0, 3], points[:, 3, 3], points[:, 3, 0]
    collapsed = _distance(c00, c03) < EPSILON                 # the u = 0 edge is a point: use P33
    v1 = np.where(collapsed[:, None], c33, c03)
    v2 = c30
    bad = np.where(collapsed, (_distance(c00, c33) < EPSILON) | (_distance(c33, c30) < EPSILON),
                   _distance(c03, c30) < EPSILON)
    e1, e2 = c00 - v1, v2 - v1
    n = np.cross(e1, e2)
    length = np.sum(n * n, axis=1)
    bad |= length <= BEZIER_EPSILON * np.sum(e1 * e1, axis=1) * np.sum(e2 * e2, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        n = n / np.sqrt(length)[:, None]
        d = -np.sum(n * c00, axis=1)
        size = np.sqrt(np.sum(n * n, axis=1))
        far = np.abs((np.einsum("nijk,nk->nij", points, n) + d[:, None, None]) / size[:, None, None])
    far = np.where((size < EPSILON)[:, None, None], 0.0, far)
    return np.where(bad, -1.0, far.reshape(len(points), -1).max(axis=1))


def pieces(points, u_steps, v_steps, flat):
    """The pieces POV-Ray cuts patch ``points`` (4, 4, 3) into: (corners (n, 4, 4, 3) control points,
    uv bounds (n, 4): u0, u1, v0, v1)."""
    work, bounds = points[None].astype(np.float64), np.array([[0.0, 1.0, 0.0, 1.0]])
    done_points, done_bounds = [], []
    depth = 0
    while len(work):
        measure = flatness(work)
        leaf = ((measure >= 0.0) & (measure < flat)) | (depth >= u_steps and depth >= v_steps)
        done_points.append(work[leaf])
        done_bounds.append(bounds[leaf])
        work, bounds = work[~leaf], bounds[~leaf]
        u0, u1, v0, v1 = bounds.T
        um, vm = (u0 + u1) / 2.0, (v0 + v1) / 2.0
        if depth < u_steps:
            low, high = _split(work, 1)
            work = np.concatenate([low, high])
            bounds = np.concatenate([np.stack([u0, um, v0, v1], 1), np.stack([um, u1, v0, v1], 1)])
            u0, u1, v0, v1 = bounds.T
            vm = (v0 + v1) / 2.0
        if depth < v_steps:
            low, high = _split(work, 2)
            work = np.concatenate([low, high])
            bounds = np.concatenate([np.stack([u0, u1, v0, vm], 1), np.stack([u0, u1, vm, v1], 1)])
        depth += 1
    return np.concatenate(done_points), np.concatenate(done_bounds)


def patch_normals(points, u, v):
    """The unit normals dP/du x dP/dv of the patch ``points`` (4, 4, 3) at parameters u, v (n,);
    <1, 0, 0> where the tangents are (nearly) parallel, as bezier.cpp gives it."""
    u, v = np.asarray(u, np.float64), np.asarray(v, np.float64)
    pu, qu, pv, qv = [np.ones_like(u)], [np.ones_like(u)], [np.ones_like(v)], [np.ones_like(v)]
    for k in range(1, 4):
        pu.append(pu[-1] * u)
        qu.append(qu[-1] * (1.0 - u))
        pv.append(pv[-1] * v)
        qv.append(qv[-1] * (1.0 - v))
    dpu = [np.zeros_like(u)] + [k * pu[k - 1] for k in range(1, 4)]
    dqu = [np.zeros_like(u)] + [-k * qu[k - 1] for k in range(1, 4)]
    dpv = [np.zeros_like(v)] + [k * pv[k - 1] for k in range(1, 4)]
    dqv = [np.zeros_like(v)] + [-k * qv[k - 1] for k in range(1, 4)]
    tu, tv = np.zeros((len(u), 3)), np.zeros((len(u), 3))
    for i in range(4):
        for j in range(4):
            c = BINOMIAL[i] * BINOMIAL[j]
            ut, vt = pu[i] * qu[3 - i], pv[j] * qv[3 - j]
            tu += (c * vt * (dpu[i] * qu[3 - i] + pu[i] * dqu[3 - i]))[:, None] * points[i, j]
            tv += (c * ut * (dpv[j] * qv[3 - j] + pv[j] * dqv[3 - j]))[:, None] * points[i, j]
    n = np.cross(tu, tv)
    t = np.sum(n * n, axis=1)
    good = t > BEZIER_EPSILON * np.sum(tu * tu, axis=1) * np.sum(tv * tv, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        n = n / np.sqrt(t)[:, None]
    return np.where(good[:, None], n, np.array([1.0, 0.0, 0.0]))


def triangles(points, u_steps, v_steps, flat):
    """The patch's triangles: (corners (n, 3, 3), the patch's normals at them (n, 3, 3)); the
    triangles bezier.cpp never hits (degenerate ones) are left out."""
    corner, bound = pieces(points, u_steps, v_steps, flat)
    u0, u1, v0, v1 = bound.T
    c00, c03, c33, c30 = corner[:, 0, 0], corner[:, 0, 3], corner[:, 3, 3], corner[:, 3, 0]
    tri = np.concatenate([np.stack([c00, c03, c33], 1), np.stack([c00, c33, c30], 1)])
    tu = np.concatenate([np.stack([u0, u0, u1], 1), np.stack([u0, u1, u1], 1)])
    tv = np.concatenate([np.stack([v0, v1, v1], 1), np.stack([v0, v1, v0], 1)])
    e0, e1 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    w = np.cross(e0, e1)
    kept = np.sum(w * w, axis=1) > BEZIER_EPSILON * np.sum(e0 * e0, axis=1) * np.sum(e1 * e1, axis=1)
    tri, tu, tv = tri[kept], tu[kept], tv[kept]
    normals = patch_normals(points, tu.ravel(), tv.ravel()).reshape(-1, 3, 3)
    return tri, normals


class BicubicPatch(Mesh):
    """bicubic_patch: control points ``points`` (4, 4, 3), indexed [u][v] as written (rows of four)."""
    keyword = "bicubic_patch"

    def __init__(self, points, *, patch_type=1, u_steps=0, v_steps=0, flatness=0.0, **kw):
        self.points = np.asarray(points, np.float64).reshape(4, 4, 3)
        self.patch_type, self.u_steps, self.v_steps, self.flat = patch_type, int(u_steps), int(v_steps), flatness
        tri, normals = triangles(self.points, self.u_steps, self.v_steps, self.flat)
        super().__init__(*self._mesh(tri, normals), **kw)

    @staticmethod
    def _mesh(tri, normals):
        """(vertices, faces, normals, normal faces) of separate smooth triangles."""
        if len(tri) == 0:
            raise ValueError("the bicubic_patch has no area (all of its triangles are degenerate)")
        faces = np.arange(3 * len(tri)).reshape(-1, 3)
        return tri.reshape(-1, 3), faces, normals.reshape(-1, 3), faces

    def transformed(self, t):
        """Move the control points (POV-Ray's way, so that flatness is measured where they are) and
        cut the patch again; the texture moves with it."""
        if self.transform is not IDENTITY:
            return super().transformed(t)
        self.points = t.point(self.points.reshape(-1, 3)).reshape(4, 4, 3)
        tri, normals = triangles(self.points, self.u_steps, self.v_steps, self.flat)
        self.set_triangles(*self._mesh(tri, normals))
        self._more = self._row = None
        if self.texture is not None:
            self.texture = self.texture.transformed(t)
        return self
