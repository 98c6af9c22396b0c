"""lemon { <apex>, apex_radius, <base>, base_radius, inner_radius [open] }: POV-Ray 3.8's lemon.

The inner part of a spindle torus about the segment from base to apex, between two end caps.
As POV-Ray builds it (lemon.cpp, its parser): in the lemon's own space the axis is z, the base
at z = 0 and the apex at z = 1 (the shape is scaled by the segment's length, so the radii are
divided by it).  The meridian is an arc of the circle of radius ``inner`` through the rims
<base_radius, 0> and <apex_radius, 1>, centred at <CENTRE_X, CENTRE_Z> with CENTRE_X <= 0 (on
the far side of the axis), so the surface revolved is the torus's lemon, not its apple.  The
parser raises an inner radius too small for such a circle to the smallest that fits (the
centre on the axis: then the side is a sphere), with POV-Ray's warning.

The side's crossings are the torus's quartic's roots, solved by POV-Ray's solver (``sturm``
honoured), kept between the caps' planes where they lie on the circle within POV-Ray's 1e-4
(of the squared radius); a sphere's two when the centre is on the axis.  The caps (unless
``open``) are the discs of the two rims.  Unlike POV-Ray, which solves from the ray's origin and
keeps what lies ahead, the line is solved from where it enters a sphere around the lemon: every
crossing of the whole line is found (for CSG) and the quartic is well conditioned there.  A
closed lemon's crossings are then kept only where the inside test changes across them, so
the list alternates in and out whatever the tolerances let through (at a rim, side and cap
meet).  An open lemon's solid is the closed one's (POV-Ray's inside test ignores ``open``)
but its caps have no surface: its cap crossings are listed as GHOST (the ray goes in or out
of the solid there without hitting anything), as POV-Ray's CSG, keeping the side's crossings
that the other members' inside tests allow and theirs inside the lemon, shows it.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..polysolve import solve
from ..transform import Transform
from .base import GHOST, Primitive, first_listed, insert_sorted, kept_where_inside_changes
from .cone import axis_frame

EPSILON = 1e-10             # POV-Ray's: a ray this near parallel to the caps misses them; a degenerate axis
LEMON_TOLERANCE = 1e-10     # POV-Ray's: a circle's centre this near the axis makes the side a sphere
ROOT_TOLERANCE = 1e-4       # POV-Ray's: how far off the circle (squared) a root of the quartic may lie
BOUND_GROWTH = 1.1          # the sphere solved from, this much larger than the one about the lemon
# the row: the rims' radii, the circle's radius and centre, the bounding sphere's radius, closed, sturm
APEX_RADIUS, BASE_RADIUS, INNER, CENTRE_X, CENTRE_Z, BOUND, CLOSED, STURM = range(8)
SIDE, BASE_CAP, APEX_CAP = range(3)


@kernel(inline=True)
def inside(par, i, x, y, z):
    """POV-Ray's inside test: between the caps' planes and within the circle revolved."""
    if z < 0.0 or z > 1.0:
        return False
    h = math.sqrt(x * x + y * y)
    return (h - par[i, CENTRE_X]) ** 2 + (z - par[i, CENTRE_Z]) ** 2 < par[i, INNER] ** 2


@kernel(inline=True)
def on_side(par, i, x, y, z):
    """Whether a root of the side's equation at <x, y, z> is the lemon's: between the caps' planes,
    on the circle whose centre is across the axis (not the apple's) within ROOT_TOLERANCE."""
    if z < 0.0 or z > 1.0:
        return False
    h = math.sqrt(x * x + y * y)
    off = (h - par[i, CENTRE_X]) ** 2 + (z - par[i, CENTRE_Z]) ** 2
    return abs(off - par[i, INNER] ** 2) < ROOT_TOLERANCE


@kernel(inline=True)
def side_roots(par, i, px, py, pz, ux, uy, uz, roots):
    """Depths along the unit ray from p where it meets the whole torus (a sphere when the circle's
    centre is on the axis), unsorted, into ``roots``; their count."""
    r2 = par[i, INNER] ** 2
    qz = pz - par[i, CENTRE_Z]
    big = par[i, CENTRE_X] ** 2
    if par[i, CENTRE_X] < -LEMON_TOLERANCE:
        k1 = px * px + py * py + qz * qz - big - r2
        k2 = px * ux + py * uy + qz * uz
        c = np.empty(5)
        c[0] = 1.0
        c[1] = 4.0 * k2
        c[2] = 2.0 * (k1 + 2.0 * (k2 * k2 + big * uz * uz))
        c[3] = 4.0 * (k2 * k1 + 2.0 * big * qz * uz)
        c[4] = k1 * k1 + 4.0 * big * (qz * qz - r2)
        # no root sits at the start (it is outside the lemon): nothing to lower the order for
        return solve(c, 4, par[i, STURM] != 0.0, 0.0, roots)
    closest = -(px * ux + py * uy + qz * uz)
    half2 = r2 - (px * px + py * py + qz * qz) + closest * closest
    if half2 > EPSILON:
        half = math.sqrt(half2)
        roots[0], roots[1] = closest - half, closest + half
        return 2
    return 0


@kernel(inline=True)
def on_cap(x, y, radius):
    """Whether a point of a cap's plane lies on its disc (its rim included, as POV-Ray has it)."""
    return x * x + y * y <= radius * radius


@kernel(inline=True)
def alternating(par, i, ox, oy, oz, dx, dy, dz, ts, parts, n):
    """Keep of the sorted crossings those where the inside test changes (outside before the first
    and after the last); the count kept."""
    inside_after = np.zeros(max(n, 1), np.bool_)
    for k in range(n - 1):
        t = 0.5 * (ts[k] + ts[k + 1])
        inside_after[k] = inside(par, i, ox + t * dx, oy + t * dy, oz + t * dz)
    return kept_where_inside_changes(ts, parts, n, inside_after)


@kernel(inline=True)
def listed(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Every crossing of the line, sorted into ts/parts (parameters of the ray as given); their count."""
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    if length == 0.0:
        return 0
    ux, uy, uz = dx / length, dy / length, dz / length
    # where the line enters the sphere about the lemon (centred at <0, 0, 1/2>): solved from there
    cz = oz - 0.5
    b = ox * ux + oy * uy + cz * uz
    disc = b * b - (ox * ox + oy * oy + cz * cz - par[i, BOUND] ** 2)
    if not disc > 0.0:
        return 0
    shift = -b - math.sqrt(disc)
    px, py, pz = ox + shift * ux, oy + shift * uy, oz + shift * uz
    roots = np.empty(4)
    n = 0
    for k in range(side_roots(par, i, px, py, pz, ux, uy, uz, roots)):
        t = roots[k]
        if on_side(par, i, px + t * ux, py + t * uy, pz + t * uz):
            n = insert_sorted(ts, parts, n, (shift + t) / length, SIDE)
    closed = par[i, CLOSED] != 0.0
    if abs(uz) > EPSILON:
        t = -pz / uz
        if on_cap(px + t * ux, py + t * uy, par[i, BASE_RADIUS]):
            n = insert_sorted(ts, parts, n, (shift + t) / length, BASE_CAP if closed else GHOST)
        t = (1.0 - pz) / uz
        if on_cap(px + t * ux, py + t * uy, par[i, APEX_RADIUS]):
            n = insert_sorted(ts, parts, n, (shift + t) / length, APEX_CAP if closed else GHOST)
    return alternating(par, i, ox, oy, oz, dx, dy, dz, ts, parts, n)


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    parts = np.empty(6, np.int64)
    return first_listed(scratch, parts, listed(par, i, ox, oy, oz, dx, dy, dz, scratch, parts), tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    return listed(par, i, ox, oy, oz, dx, dy, dz, ts, parts), False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    """A cap's axis, or away from the circle's centre revolved to the point's side of the axis."""
    if part == BASE_CAP:
        return 0.0, 0.0, -1.0
    if part == APEX_CAP:
        return 0.0, 0.0, 1.0
    h = math.sqrt(px * px + py * py)
    pull = par[i, CENTRE_X] / h if h > 0.0 else 0.0
    return px - px * pull, py - py * pull, pz - par[i, CENTRE_Z]


def smallest_inner_radius(base_radius, apex_radius):
    """The radius of the circle through the rims <base_radius, 0> and <apex_radius, 1> (a unit
    axis) whose centre is on the axis: no circle through both with its centre across it is smaller."""
    a2, b2 = base_radius * base_radius, apex_radius * apex_radius
    return math.sqrt(a2 * a2 - 2.0 * a2 * (b2 - 1.0) + (b2 + 1.0) ** 2) / 2.0


class Lemon(Primitive):
    """lemon { <apex>, apex_radius, <base>, base_radius, inner_radius [open] }, as POV-Ray's parser
    reads it (the apex first).  ``raised``: the inner radius given was too small (it is raised
    to the smallest, as POV-Ray does, which warns)."""
    keyword = "lemon"
    most_crossings = 6

    def __init__(self, apex=(0, 0, 1), apex_radius=0.0, base=(0, 0, 0), base_radius=0.0, inner_radius=0.5,
                 open=False, **kw):
        super().__init__(**kw)
        if min(apex_radius, base_radius, inner_radius) < 0:
            raise ValueError("All radii must be positive")
        length = float(np.linalg.norm(np.subtract(apex, base, dtype=float)))
        if length < EPSILON:
            raise ValueError("Degenerate lemon.")
        frame, _ = axis_frame(base, apex)
        self.length, self.open, self.sturm = length, bool(open), False
        a, b, r = base_radius / length, apex_radius / length, inner_radius / length
        low = smallest_inner_radius(a, b)
        self.raised = r < low
        r = max(r, low)
        spread = (a - b) ** 2 + 1.0
        f = math.sqrt(max(4.0 * r * r - spread, 0.0) / spread)
        self.base_radius, self.apex_radius, self.inner = a, b, r
        self.centre_x, self.centre_z = (a + b - f) / 2.0, ((b - a) * f + 1.0) / 2.0
        self.transform = Transform.scale(length).then(frame).then(self.transform)

    @property
    def widest(self) -> float:
        """The largest distance of the lemon from its axis (POV-Ray's bounding box's)."""
        if self.centre_z < 0.0:
            return self.base_radius
        if self.centre_z > 1.0:
            return self.apex_radius
        return self.inner + self.centre_x

    def parameters(self):
        bound = BOUND_GROWTH * math.sqrt(self.widest ** 2 + 0.25)
        return [self.apex_radius, self.base_radius, self.inner, self.centre_x, self.centre_z, bound,
                float(not self.open), float(self.sturm)]

    def local_bounds(self):
        m = self.widest
        return np.array([-m, -m, 0.0]), np.array([m, m, 1.0])
