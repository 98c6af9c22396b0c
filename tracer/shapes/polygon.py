"""polygon { n, <p1>, ... }: a flat polygon (or several, even-odd), infinitely thin.

As POV-Ray sets one up (polygon.cpp): the first point is the origin of the
polygon's frame, its axes u and v lie in the points' plane (from the first
points that are not on a line) and w is the plane's normal; every point is
kept as its (u, v) coordinates.  A ray, carried into that frame and
normalised, crosses the plane z = 0 at depth -oz / dz (rays within 1e-10 of
parallel miss, hits nearer than 1e-8 are ignored), and the point is inside
when a half-line from it towards +u crosses the outline an odd number of
times (``in_polygon``).  A loop closes where a point repeats the loop's
first; the next point starts a new loop, which cuts a hole or adds an island.
POV-Ray's tolerances are lengths (and squared lengths) for a polygon of a unit
or more; a smaller one's shrink with its size (``size_factor``), so a polygon
whose points are 1000 times nearer together is still a polygon (POV-Ray drops it).
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..transform import Transform
from .base import INF, Primitive, first_of_two, thin_crossing, more, size_factor

EPSILON = 1e-10
ZERO_TOLERANCE = 1e-10      # rays this nearly parallel to the plane miss it; points this far off it are not in it
DEPTH_TOLERANCE = 1e-8      # the nearest hit, along the ray normalised in the polygon's frame
MAX_DISTANCE = 1e7
COUNT, DEGENERATE, U_LO, U_HI, V_LO, V_HI = range(6)


@kernel(inline=True)
def in_polygon(par, i, u, v):
    """Whether (u, v) is inside the outline (the even-odd rule; a repeated first point ends a loop)."""
    n = np.int64(par[i, COUNT])
    x0, y0 = more(par, i, 0), more(par, i, 1)
    first_x, first_y = x0, y0
    x1, y1 = more(par, i, 2), more(par, i, 3)
    above0 = y0 >= v
    inside = False
    k = 1
    while k < n:
        above1 = y1 >= v
        if above0 != above1:
            if ((y1 - v) * (x0 - x1) >= (x1 - u) * (y0 - y1)) == above1:
                inside = not inside
        if k < n - 2 and x1 == first_x and y1 == first_y:
            k += 1
            x0, y0 = more(par, i, 2 * k), more(par, i, 2 * k + 1)
            k += 1
            x1, y1 = more(par, i, 2 * k), more(par, i, 2 * k + 1)
            above0 = y0 >= v
            first_x, first_y = x0, y0
        else:
            x0, y0, above0 = x1, y1, above1
            k += 1
            if k < n:
                x1, y1 = more(par, i, 2 * k), more(par, i, 2 * k + 1)
    return inside


@kernel(inline=True)
def crossing(par, i, ox, oy, oz, dx, dy, dz):
    """Where the ray crosses the polygon, inf if it does not (depths signed: CSG wants the whole line)."""
    if par[i, DEGENERATE] != 0.0:
        return INF
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    if length == 0.0 or abs(dz / length) < ZERO_TOLERANCE:
        return INF
    depth = -oz / (dz / length)
    if abs(depth) > MAX_DISTANCE:
        return INF
    u, v = ox + depth * dx / length, oy + depth * dy / length
    if not (u >= par[i, U_LO] and u <= par[i, U_HI] and v >= par[i, V_LO] and v <= par[i, V_HI]):
        return INF
    if in_polygon(par, i, u, v):
        return depth / length
    return INF


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    t = crossing(par, i, ox, oy, oz, dx, dy, dz)
    scale = size_factor(max(par[i, U_HI] - par[i, U_LO], par[i, V_HI] - par[i, V_LO]))
    if t * math.sqrt(dx * dx + dy * dy + dz * dz) < DEPTH_TOLERANCE * scale:
        return INF, 0
    return first_of_two(t, 0, INF, 0, tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    t = crossing(par, i, ox, oy, oz, dx, dy, dz)
    return (thin_crossing(ts, parts, 0, t, 0) if t < INF else 0), False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    return 0.0, 0.0, 1.0


def closed_outline(points):
    """POV-Ray's reading of the points: each loop ends where its first point repeats (points
    within 1e-10 of it are made equal to it), and an open last loop is closed.  Returns
    (points, whether povc closed it)."""
    points = [np.asarray(p, float) for p in points]
    near = EPSILON * points_size_factor(points)
    start, closed = points[0], False
    k = 1
    while k < len(points):
        closed = False
        if (np.abs(start - points[k]) < near).all():
            points[k] = start
            k += 1
            if k < len(points):
                start = points[k]
            closed = True
        k += 1
    if not closed:
        points.append(start)
    return np.array(points), not closed


def points_size_factor(points):
    """The size factor of a polygon's tolerances: the largest side of its points' box."""
    points = np.asarray(points, float)
    return size_factor(float(np.max(points.max(axis=0) - points.min(axis=0))))


def polygon_frame(points):
    """(the frame taking the polygon's plane to z = 0 (a Transform from that space), the points'
    (u, v), degenerate): POV-Ray's choice of axes."""
    o = points[0]
    scale = points_size_factor(points)
    degenerate = False
    k = 1
    while k < len(points) and float(np.sum((points[k] - o) ** 2)) <= EPSILON * scale ** 2:
        k += 1
    if k == len(points):
        return Transform(), np.zeros((len(points), 2)), True
    u = points[k] - o
    k += 1
    while k < len(points):
        v = points[k] - o
        w = np.cross(u, v)
        if float(np.sum(v * v)) > EPSILON * scale ** 2 and float(np.sum(w * w)) > EPSILON * scale ** 4:
            break
        k += 1
    if k == len(points):
        return Transform(), np.zeros((len(points), 2)), True
    u = np.cross(v, w)
    v = np.cross(w, u)
    u, v, w = (a / np.linalg.norm(a) for a in (u, v, w))
    rel = points - o
    degenerate = bool((np.abs(rel @ w) > ZERO_TOLERANCE * scale).any())      # not in one plane
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = u, v, w, o
    inverse = np.eye(4)
    inverse[:3, :3] = m[:3, :3].T
    inverse[:3, 3] = -m[:3, :3].T @ o
    return Transform(m, inverse), np.stack([rel @ u, rel @ v], axis=1), degenerate


class Polygon(Primitive):
    """polygon { n, points }: the points as written (closed as POV-Ray closes them)."""
    keyword = "polygon"
    has_inside = False      # POV-Ray's inside test of a polygon is false, inverse or not
    most_crossings = 2

    def __init__(self, points, **kw):
        super().__init__(**kw)
        self.points, self.closed_by_povc = closed_outline(points)
        frame, self.uv, self.degenerate = polygon_frame(self.points)
        self.transform = frame.then(self.transform)

    def parameters(self):
        lo, hi = self.uv.min(axis=0), self.uv.max(axis=0)
        return [len(self.uv), float(self.degenerate), lo[0], hi[0], lo[1], hi[1]]

    def more_parameters(self):
        return self.uv.ravel().tolist()

    def local_bounds(self):
        lo, hi = self.uv.min(axis=0), self.uv.max(axis=0)
        pad = 1e-9 * max(float(np.max(hi - lo)), 1.0)
        return np.array([lo[0] - pad, lo[1] - pad, -pad]), np.array([hi[0] + pad, hi[1] + pad, pad])
