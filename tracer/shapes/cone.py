"""cone { base, base_radius, cap, cap_radius [open] }: a truncated cone along its axis.

In object space the axis is z, from 0 (base) to ``length`` (cap), and the
radius grows linearly from r0 to r1.  A cylinder is the case r0 == r1.
Parts: 0 the side, 1 the base cap, 2 the top cap.  par: r0, r1, length, open.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..transform import Transform
from .base import INF, Primitive, insert_sorted


def axis_frame(base, cap) -> tuple[Transform, float]:
    """A rigid transform taking the z axis (0..length) onto the segment base->cap."""
    base, cap = np.asarray(base, float), np.asarray(cap, float)
    axis = cap - base
    length = float(np.linalg.norm(axis))
    if length == 0:
        raise ValueError("degenerate axis: base and cap are the same point")
    w = axis / length
    helper = np.array([1.0, 0, 0]) if abs(w[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(helper, w); u /= np.linalg.norm(u)
    v = np.cross(w, u)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = u, v, w, base
    inv = np.eye(4)
    inv[:3, :3] = m[:3, :3].T
    inv[:3, 3] = -m[:3, :3].T @ base
    return Transform(m, inv), length


@kernel(inline=True)
def side(par, i, ox, oy, oz, dx, dy, dz):
    """The two side crossings of a cone (inf where not on the side between its caps)."""
    r0, r1, length = par[i, 0], par[i, 1], par[i, 2]
    k = (r1 - r0) / length
    rz0 = r0 + k * oz
    a = dx * dx + dy * dy - (k * dz) * (k * dz)
    b = ox * dx + oy * dy - k * dz * rz0
    c = ox * ox + oy * oy - rz0 * rz0
    disc = b * b - a * c
    if not (disc >= 0 and a != 0):
        return INF, INF
    root = math.sqrt(disc)
    s0, s1 = (-b - root) / a, (-b + root) / a
    z0, z1 = oz + s0 * dz, oz + s1 * dz
    ok0 = math.isfinite(s0) and z0 >= 0 and z0 <= length and r0 + k * z0 >= 0
    ok1 = math.isfinite(s1) and z1 >= 0 and z1 <= length and r0 + k * z1 >= 0
    return (s0 if ok0 else INF), (s1 if ok1 else INF)


@kernel(inline=True)
def cap(par, i, ox, oy, oz, dx, dy, dz, which):
    """The crossing of cap ``which``, 0 (base) or 1 (top), of a closed cone; inf if none."""
    if par[i, 3] != 0 or dz == 0:
        return INF
    z_cap = 0.0 if which == 0 else par[i, 2]
    radius = par[i, 0] if which == 0 else par[i, 1]
    s = (z_cap - oz) / dz
    x = ox + s * dx
    y = oy + s * dy
    if math.isfinite(s) and x * x + y * y <= radius * radius and radius > 0:
        return s
    return INF


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    # the candidates in the order of crossings'; the first of equal ones wins
    best, part = INF, 0
    s0, s1 = side(par, i, ox, oy, oz, dx, dy, dz)
    for s, p in ((s0, 0), (s1, 0), (cap(par, i, ox, oy, oz, dx, dy, dz, 0), 1),
                 (cap(par, i, ox, oy, oz, dx, dy, dz, 1), 2)):
        if s > tmin and s < tmax and s < best:
            best, part = s, p
    return best, part


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    s0, s1 = side(par, i, ox, oy, oz, dx, dy, dz)
    n = 0
    for t, p in ((s0, 0), (s1, 0), (cap(par, i, ox, oy, oz, dx, dy, dz, 0), 1),
                 (cap(par, i, ox, oy, oz, dx, dy, dz, 1), 2)):
        if t < INF:
            n = insert_sorted(ts, parts, n, t, p)
    return n, False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    if part == 1:
        return 0.0, 0.0, -1.0
    if part == 2:
        return 0.0, 0.0, 1.0
    k = (par[i, 1] - par[i, 0]) / par[i, 2]
    r = math.sqrt(px * px + py * py)
    safe = r if r > 0 else 1.0
    return px / safe, py / safe, -k


class Cone(Primitive):
    keyword = "cone"
    most_crossings = 4

    def __init__(self, base=(0, 0, 0), base_radius=1.0, cap=(0, 1, 0), cap_radius=0.0, open=False, **kw):
        super().__init__(**kw)
        frame, self.length = axis_frame(base, cap)
        self.r0, self.r1 = float(base_radius), float(cap_radius)
        self.open = bool(open)
        self.transform = frame.then(self.transform)

    def local_bounds(self):
        r = max(abs(self.r0), abs(self.r1))
        return np.array([-r, -r, 0.0]), np.array([r, r, self.length])

    def parameters(self):
        return [self.r0, self.r1, self.length, float(self.open)]
