"""cone { base, base_radius, cap, cap_radius [open] }: a truncated cone along its axis.

In object space the axis is z, from 0 (base) to ``length`` (cap), and the
radius grows linearly from r0 to r1.  A cylinder is the case r0 == r1.
Parts: 0 the side, 1 the base cap, 2 the top cap.
"""
from __future__ import annotations

import numpy as np

from ..transform import Transform
from .base import Shape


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


class Cone(Shape):
    def __init__(self, base=(0, 0, 0), base_radius=1.0, cap=(0, 1, 0), cap_radius=0.0, open=False, **kw):
        super().__init__(**kw)
        frame, self.length = axis_frame(base, cap)
        self.r0, self.r1 = float(base_radius), float(cap_radius)
        self.open = bool(open)
        self.transform = frame.then(self.transform)

    def local_bounds(self):
        r = max(abs(self.r0), abs(self.r1))
        return np.array([-r, -r, 0.0]), np.array([r, r, self.length])

    def crossings(self, o, d):
        n = len(o)
        k = (self.r1 - self.r0) / self.length
        # x^2 + y^2 = (r0 + k z)^2
        rz0 = self.r0 + k * o[:, 2]
        a = d[:, 0] ** 2 + d[:, 1] ** 2 - (k * d[:, 2]) ** 2
        b = o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1] - k * d[:, 2] * rz0
        c = o[:, 0] ** 2 + o[:, 1] ** 2 - rz0 ** 2
        disc = b * b - a * c
        ok = (disc >= 0) & (a != 0)
        root = np.sqrt(np.where(ok, disc, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            s0 = np.where(ok, (-b - root) / a, np.inf)
            s1 = np.where(ok, (-b + root) / a, np.inf)
        cols, parts = [], []
        for s in (s0, s1):
            with np.errstate(invalid="ignore"):
                z = o[:, 2] + s * d[:, 2]
                r = self.r0 + k * z
            good = np.isfinite(s) & (z >= 0) & (z <= self.length) & (r >= 0)
            cols.append(np.where(good, s, np.inf)); parts.append(np.zeros(n, np.int8))
        if not self.open:
            with np.errstate(divide="ignore", invalid="ignore"):
                for z_cap, radius, part in ((0.0, self.r0, 1), (self.length, self.r1, 2)):
                    s = (z_cap - o[:, 2]) / d[:, 2]
                    x = o[:, 0] + s * d[:, 0]
                    y = o[:, 1] + s * d[:, 1]
                    good = np.isfinite(s) & (x * x + y * y <= radius * radius) & (radius > 0)
                    cols.append(np.where(good, s, np.inf)); parts.append(np.full(n, part, np.int8))
        t = np.stack(cols, axis=1)
        part = np.stack(parts, axis=1)
        order = np.argsort(t, axis=1)
        t = np.take_along_axis(t, order, axis=1)
        part = np.take_along_axis(part, order, axis=1)
        # a closed cone gives an even number of crossings; open ones are surfaces only
        return t, np.zeros(n, bool), part

    def local_normal(self, p, part):
        k = (self.r1 - self.r0) / self.length
        r = np.sqrt(p[:, 0] ** 2 + p[:, 1] ** 2)
        safe = np.where(r > 0, r, 1.0)
        side = np.stack([p[:, 0] / safe, p[:, 1] / safe, np.full(len(p), -k)], axis=1)
        n = np.where((part == 0)[:, None], side, 0.0)
        n[part == 1] = (0, 0, -1)
        n[part == 2] = (0, 0, 1)
        return n
