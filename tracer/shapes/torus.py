"""torus { major, minor }: a ring around the y axis, in the xz plane.

    (x^2 + y^2 + z^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2)

The quartic along a ray is badly conditioned far from the torus, so each
ray's origin is first moved to where it enters the bounding sphere, and the
direction is normalised; roots found there are polished and shifted back.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..roots import quartic_roots
from .base import INF, Primitive, first_root


@kernel(inline=True)
def roots(par, i, ox, oy, oz, dx, dy, dz, out):
    """The torus's crossings (4, sorted, inf padded; an odd last one dropped); their count."""
    R, r = par[i, 0], par[i, 1]
    for k in range(4):
        out[k] = INF
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    scale = length if length > 0 else 1.0
    ux, uy, uz = dx / scale, dy / scale, dz / scale
    bound = R + r
    b = ox * ux + oy * uy + oz * uz
    c = ox * ox + oy * oy + oz * oz - bound * bound
    disc = b * b - c
    if not disc > 0:
        return 0
    # start where the ray enters the bounding sphere: the quartic is well conditioned there
    shift = max(-b - math.sqrt(disc), 0.0)
    px, py, pz = ox + shift * ux, oy + shift * uy, oz + shift * uz
    a_ = px * ux + py * uy + pz * uz
    b_ = px * px + py * py + pz * pz + R * R - r * r
    dxz = ux * ux + uz * uz
    pdxz = px * ux + pz * uz
    pxz = px * px + pz * pz
    quartic_roots(4 * a_, 4 * a_ * a_ + 2 * b_ - 4 * R * R * dxz, 4 * a_ * b_ - 8 * R * R * pdxz,
                   b_ * b_ - 4 * R * R * pxz, out)
    n = 0
    for k in range(4):
        out[k] = (out[k] + shift) / length
        if math.isfinite(out[k]):
            n += 1
    if n % 2 == 1:
        out[n - 1] = INF
        n -= 1
    return n


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    return first_root(scratch, roots(par, i, ox, oy, oz, dx, dy, dz, scratch), tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    n = roots(par, i, ox, oy, oz, dx, dy, dz, ts)
    for k in range(n):
        parts[k] = 0
    return n, False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    """The gradient of the quartic."""
    R, r = par[i, 0], par[i, 1]
    k = px * px + py * py + pz * pz + R * R - r * r
    return 4 * k * px - 8 * R * R * px, 4 * k * py, 4 * k * pz - 8 * R * R * pz


class Torus(Primitive):
    keyword = "torus"
    most_crossings = 4

    def __init__(self, major=1.0, minor=0.25, **kw):
        super().__init__(**kw)
        self.major, self.minor = float(major), float(minor)

    def local_bounds(self):
        R, r = self.major, self.minor
        return np.array([-R - r, -r, -R - r]), np.array([R + r, r, R + r])

    def parameters(self):
        return [self.major, self.minor]
