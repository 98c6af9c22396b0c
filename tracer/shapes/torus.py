"""torus { major, minor }: a ring around the y axis, in the xz plane.

    (x^2 + y^2 + z^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2)

The quartic along a ray is badly conditioned far from the torus, so each
ray's origin is first moved to where it enters the bounding sphere, and the
direction is normalised; roots found there are polished and shifted back.
"""
from __future__ import annotations

import numpy as np

from ..roots import quartic_real_roots
from .base import Shape


class Torus(Shape):
    def __init__(self, major=1.0, minor=0.25, **kw):
        super().__init__(**kw)
        self.major, self.minor = float(major), float(minor)

    def local_bounds(self):
        R, r = self.major, self.minor
        return np.array([-R - r, -r, -R - r]), np.array([R + r, r, R + r])

    def crossings(self, o, d):
        n = len(o)
        R, r = self.major, self.minor
        t = np.full((n, 4), np.inf)
        length = np.linalg.norm(d, axis=1)
        u = d / np.where(length > 0, length, 1.0)[:, None]
        # enter the bounding sphere (radius R + r) first
        bound = R + r
        b = np.einsum("ij,ij->i", o, u)
        c = np.einsum("ij,ij->i", o, o) - bound * bound
        disc = b * b - c
        near = disc > 0
        if not near.any():
            return t, np.zeros(n, bool), np.zeros((n, 4), np.int8)
        rows = np.nonzero(near)[0]
        shift = np.maximum(-b[rows] - np.sqrt(disc[rows]), 0.0)
        p = o[rows] + shift[:, None] * u[rows]
        v = u[rows]
        a_ = np.einsum("ij,ij->i", p, v)
        b_ = np.einsum("ij,ij->i", p, p) + R * R - r * r
        dxz = v[:, 0] ** 2 + v[:, 2] ** 2
        pdxz = p[:, 0] * v[:, 0] + p[:, 2] * v[:, 2]
        pxz = p[:, 0] ** 2 + p[:, 2] ** 2
        s = quartic_real_roots(
            4 * a_,
            4 * a_ * a_ + 2 * b_ - 4 * R * R * dxz,
            4 * a_ * b_ - 8 * R * R * pdxz,
            b_ * b_ - 4 * R * R * pxz,
        )
        t[rows] = (s + shift[:, None]) / length[rows, None]
        # a tangent ray can leave an odd count; drop the last lone crossing
        count = np.isfinite(t).sum(axis=1)
        odd = count % 2 == 1
        t[odd, np.maximum(count[odd] - 1, 0)] = np.inf
        return t, np.zeros(n, bool), np.zeros((n, 4), np.int8)

    def local_normal(self, p, part):
        R, r = self.major, self.minor
        k = np.einsum("ij,ij->i", p, p) + R * R - r * r
        g = 4 * k[:, None] * p
        g[:, 0] -= 8 * R * R * p[:, 0]
        g[:, 2] -= 8 * R * R * p[:, 2]
        return g
