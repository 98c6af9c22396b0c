"""ovus { bottom_radius, top_radius }: an egg, two spheres joined by a spindle torus.

As POV-Ray builds it (parse.cpp, ovus.cpp): the bottom sphere of radius Rb at the
origin, the top sphere of radius Rt centred at <0, Rb, 0>, and between the heights
``BOTTOM_Y`` and ``TOP_Y`` the inner part ("lemon") of a torus around the y axis,
its tube of radius C centred at <-H, V> in the (horizontal, y) plane, tangent to both
spheres (POV-Ray's parser computes C, V, H, BOTTOM_Y and TOP_Y: ``Ovus.__init__``).

Along a ray normalised in the ovus's space: a sphere is tested only when the ray
starts inside it or its centre lies ahead; its crossings count below ``BOTTOM_Y``
(bottom) or above ``TOP_Y`` (top).  When both crossings of a sphere count, nothing
further is tested.  The torus's quartic is solved by POV-Ray's solver (order
lowered for a root within 1e-4 of the origin); of its roots, in the solver's order
from the last, those between the two heights within 1e-4 of the tube are kept (the
first kept one while none positive is, then the last).  Only crossings beyond
1e-10 count (POV-Ray reports none behind the origin): the closest hit (``first``).

For CSG (``crossings``) the same depths are found from where the line enters a sphere
about the ovus, so every crossing of the whole line is listed (the ray starts outside,
at t = -inf), and kept only where POV-Ray's inside test changes across them: POV-Ray's
CSG keeps the crossings ahead that its inside tests of the other members allow, and
that list alternates in and out whatever the tolerances let through where a sphere
meets the spindle.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..polysolve import solve
from .base import Primitive, first_listed, insert_sorted, kept_where_inside_changes

EPSILON = 1e-10
ROOT_TOLERANCE = 1e-4
BOUND_GROWTH = 1.1      # the sphere the whole line is solved from, this much larger than the one about the ovus
# the row: the two radii, the tube's radius C, its centre's height V and distance H, the band, sturm
BOTTOM, TOP, TUBE, TUBE_Y, TUBE_X, BOTTOM_Y, TOP_Y, STURM = range(8)
BOTTOM_SPHERE, TOP_SPHERE, SPINDLE = range(3)


@kernel(inline=True)
def sphere_depths(cx, cy, cz, radius, ox, oy, oz, ux, uy, uz):
    """The two depths along the unit ray of the sphere at c, or (-100, -100) when it is not tested
    or missed (POV-Ray's marker)."""
    ax, ay, az = cx - ox, cy - oy, cz - oz
    oc2 = ax * ax + ay * ay + az * az
    closest = ax * ux + ay * uy + az * uz
    r2 = radius * radius
    if oc2 < r2 or closest > EPSILON:
        half2 = r2 - oc2 + closest * closest
        if half2 > EPSILON:
            half = math.sqrt(half2)
            return closest - half, closest + half
    return -100.0, -100.0


@kernel(inline=True)
def depths(par, i, ox, oy, oz, ux, uy, uz, out, lowered):
    """POV-Ray's six depths (bottom sphere 2, top sphere 2, spindle 2) into out[0:6], -100 unset;
    the quartic's order lowered for a root within ``lowered`` of the origin."""
    for k in range(6):
        out[k] = -100.0
    low, high = par[i, BOTTOM_Y], par[i, TOP_Y]
    counted = 0
    d1, d2 = sphere_depths(0.0, 0.0, 0.0, par[i, BOTTOM], ox, oy, oz, ux, uy, uz)
    if d1 != -100.0 or d2 != -100.0:
        out[0], out[1] = d1, d2
        counted += (oy + d1 * uy < low) + (oy + d2 * uy < low)
    if counted > 1:
        return
    d3, d4 = sphere_depths(0.0, par[i, BOTTOM], 0.0, par[i, TOP], ox, oy, oz, ux, uy, uz)
    if d3 != -100.0 or d4 != -100.0:
        out[2], out[3] = d3, d4
        counted += (oy + d3 * uy > high) + (oy + d4 * uy > high)
    if counted > 1:
        return
    big, small = par[i, TUBE_X] ** 2, par[i, TUBE] ** 2
    px, py, pz = ox, oy - par[i, TUBE_Y], oz
    k1 = px * px + pz * pz + py * py - big - small
    k2 = px * ux + pz * uz + py * uy
    c = np.empty(5)
    c[0] = 1.0
    c[1] = 4.0 * k2
    c[2] = 2.0 * (k1 + 2.0 * (k2 * k2 + big * uy * uy))
    c[3] = 4.0 * (k2 * k1 + 2.0 * big * py * uy)
    c[4] = k1 * k1 + 4.0 * big * (py * py - small)
    roots = np.empty(4)
    n = solve(c, 4, par[i, STURM] != 0.0, lowered, roots)
    while n > 0:
        n -= 1
        t = roots[n]
        y = oy + t * uy
        if y > low and y < high:
            x, z = ox + t * ux, oz + t * uz
            h = math.sqrt(x * x + z * z)
            off = (h + par[i, TUBE_X]) ** 2 + (y - par[i, TUBE_Y]) ** 2
            if abs(off - small) < ROOT_TOLERANCE:
                if out[4] < 0:
                    out[4] = t
                else:
                    out[5] = t


@kernel(inline=True)
def accepted(par, i, k, t, oy, uy):
    """Whether depth k (of the six) is a crossing POV-Ray reports."""
    if not t > EPSILON:
        return False
    if k < 2:
        return oy + t * uy < par[i, BOTTOM_Y]
    if k < 4:
        return oy + t * uy > par[i, TOP_Y]
    return True


@kernel(inline=True)
def listed(par, i, ox, oy, oz, ux, uy, uz, shift, length, lowered, ts, parts):
    """The crossings POV-Ray reports from <ox, oy, oz> along the unit ray u, sorted into ts/parts as
    parameters (shift + depth) / length; their count."""
    six = np.empty(6)
    depths(par, i, ox, oy, oz, ux, uy, uz, six, lowered)
    n = 0
    for k in range(6):
        if accepted(par, i, k, six[k], oy, uy):
            n = insert_sorted(ts, parts, n, (shift + six[k]) / length, k // 2)
    return n


@kernel(inline=True)
def bounding_radius(par, i):
    """The radius of the sphere the whole line is solved from, centred at <0, TOP / 2, 0> (half way
    up the ovus, from -BOTTOM to BOTTOM + TOP)."""
    wide = max(par[i, BOTTOM], par[i, TOP])
    half = par[i, BOTTOM] + 0.5 * par[i, TOP]
    return BOUND_GROWTH * math.sqrt(wide * wide + half * half)


@kernel(inline=True)
def line_crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Every crossing of the whole line where the inside test changes, sorted into ts/parts
    (parameters of the ray as given); their count."""
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    if length == 0.0:
        return 0
    ux, uy, uz = dx / length, dy / length, dz / length
    cy = oy - 0.5 * par[i, TOP]
    b = ox * ux + cy * uy + oz * uz
    disc = b * b - (ox * ox + cy * cy + oz * oz - bounding_radius(par, i) ** 2)
    if not disc > 0.0:
        return 0
    shift = -b - math.sqrt(disc)
    # from outside every sphere the quartic has no root at the start: no order to lower
    n = listed(par, i, ox + shift * ux, oy + shift * uy, oz + shift * uz, ux, uy, uz, shift, length, 0.0,
               ts, parts)
    inside_after = np.zeros(max(n, 1), np.bool_)
    for k in range(n - 1):
        t = 0.5 * (ts[k] + ts[k + 1])
        inside_after[k] = inside(par, i, ox + t * dx, oy + t * dy, oz + t * dz)
    return kept_where_inside_changes(ts, parts, n, inside_after)


@kernel(inline=True)
def inside(par, i, x, y, z):
    """POV-Ray's inside test: in either sphere, or within the spindle between the two heights."""
    rb, rt = par[i, BOTTOM], par[i, TOP]
    if x * x + y * y + z * z < rb * rb:
        return True
    if x * x + (y - rb) ** 2 + z * z < rt * rt:
        return True
    if y > par[i, BOTTOM_Y] and y < par[i, TOP_Y]:
        h = math.sqrt(x * x + z * z)
        return (h + par[i, TUBE_X]) ** 2 + (y - par[i, TUBE_Y]) ** 2 < par[i, TUBE] ** 2
    return False


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    """The first of the crossings POV-Ray reports from the ray's origin, in (tmin, tmax)."""
    parts = np.empty(6, np.int64)
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    if length == 0.0:
        return first_listed(scratch, parts, 0, tmin, tmax)
    n = listed(par, i, ox, oy, oz, dx / length, dy / length, dz / length, 0.0, length, ROOT_TOLERANCE,
               scratch, parts)
    return first_listed(scratch, parts, n, tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Every crossing of the whole line (for CSG): the ray starts outside."""
    return line_crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts), False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    if part == BOTTOM_SPHERE:
        return px, py, pz
    if part == TOP_SPHERE:
        return px, py - par[i, BOTTOM], pz
    h = math.sqrt(px * px + pz * pz)
    spread = par[i, TUBE_X] / h if h > 0 else 0.0
    return px + px * spread, py - par[i, TUBE_Y], pz + pz * spread


class Ovus(Primitive):
    """ovus { bottom_radius, top_radius } with top_radius < 2 bottom_radius (POV-Ray makes a sphere of
    the others: the compiler does too)."""
    keyword = "ovus"
    most_crossings = 6

    def __init__(self, bottom, top, **kw):
        super().__init__(**kw)
        rb, rt = float(bottom), float(top)
        if rb < 0 or rt < 0:
            raise ValueError("Both Ovus radii must be positive")
        if not rt < 2.0 * rb:
            raise ValueError("an ovus whose top radius is at least twice its bottom radius is a sphere")
        self.bottom, self.top, self.sturm = rb, rt, False
        if rb > rt:
            tube = 2.0 * rb
            tube_y = 2.0 * rt - rb - rt * rt / (2.0 * rb)
            tube_x = math.sqrt(rb * rb - tube_y * tube_y)
            low = -tube_y
            high = (rb - tube_y) * rt / (tube - rt) + rb
        else:
            tube = 2.0 * rt
            tube_y = -2.0 * rt + rb + 1.5 * rt * rt / rb
            tube_x = math.sqrt(rt * rt - (tube_y - rb) ** 2)
            high = 2.0 * rb - tube_y
            low = -tube_y * rb / (tube - rb)
        self.tube, self.tube_y, self.tube_x, self.low, self.high = tube, tube_y, tube_x, low, high

    def parameters(self):
        return [self.bottom, self.top, self.tube, self.tube_y, self.tube_x, self.low, self.high, float(self.sturm)]

    def local_bounds(self):
        r = max(self.bottom, self.top) * 1.01           # generous: the spindle stays within both radii
        return np.array([-r, -1.01 * self.bottom, -r]), np.array([r, 1.01 * (self.bottom + self.top), r])
