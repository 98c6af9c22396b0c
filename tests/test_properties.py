"""Property-based tests (hypothesis): the tracer's geometry against brute-force references.

* random rays against random primitives, and random transformed instances of
  them, agree with dense sampling of the solid's inside function along the
  ray (a disc, which has no inside, with sign changes of its plane's height);
* torus crossings agree with the quartic's roots found by mpmath at 50 digits;
* CSG (``tracer.intervals.combine`` and the ``tracer.csg`` nodes) agrees with
  point membership sampled along the ray;
* random transform chains round-trip, and normals stay perpendicular to
  transformed tangents.

Runs are derandomized (the same examples every run) with modest example counts.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from tracer import Transform
from tracer.csg import Difference, Intersection, Merge, Union
from tracer.instance import Instance
from tracer.intervals import Intervals, combine
from tracer.shapes import Box, Cone, Cylinder, Disc, Plane, Sphere, Torus

PROFILE = settings(derandomize=True, max_examples=40, deadline=None, database=None,
                   suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

RAYS = 12            # rays per example
SPAN = 14.0          # sample t in [-SPAN, SPAN] (origins within 3 of the origin, unit directions)
SAMPLES = 14001      # step 0.002
STEP = 2 * SPAN / (SAMPLES - 1)


# ---------------------------------------------------------------- strategies

def floats(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False, width=64)


def vec(lo, hi):
    return st.tuples(floats(lo, hi), floats(lo, hi), floats(lo, hi)).map(np.array)


def unit_vectors():
    return vec(-1, 1).filter(lambda v: np.linalg.norm(v) > 0.1).map(lambda v: v / np.linalg.norm(v))


@st.composite
def rays(draw, n=RAYS):
    o = np.array([draw(vec(-3, 3)) for _ in range(n)])
    d = np.array([draw(unit_vectors()) for _ in range(n)])
    return o, d


def _cone_axis_ok(base, cap):
    return np.linalg.norm(np.asarray(cap) - np.asarray(base)) > 0.3


@st.composite
def primitives(draw):
    """(shape node, inside(points (..., 3)) in the shape's own parent space)."""
    kind = draw(st.sampled_from(["sphere", "box", "cylinder", "cone", "torus", "plane"]))
    if kind == "sphere":
        c, r = draw(vec(-1, 1)), draw(floats(0.3, 1.5))
        return Sphere(c, r), lambda p: np.linalg.norm(p - c, axis=-1) < r
    if kind == "box":
        a, b = draw(vec(-1.5, 1.5)), draw(vec(-1.5, 1.5))
        assume(np.all(np.abs(a - b) > 0.1))
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        return Box(a, b), lambda p: np.all((p > lo) & (p < hi), axis=-1)
    if kind in ("cylinder", "cone"):
        base, cap = draw(vec(-1.5, 1.5)), draw(vec(-1.5, 1.5))
        assume(_cone_axis_ok(base, cap))
        r0 = draw(floats(0.2, 1.2))
        r1 = r0 if kind == "cylinder" else draw(floats(0.0, 1.2))
        shape = Cylinder(base, cap, r0) if kind == "cylinder" else Cone(base, r0, cap, r1)
        axis = cap - base
        length = np.linalg.norm(axis)
        w = axis / length

        def inside(p):
            q = p - base
            h = q @ w
            radial = np.linalg.norm(q - h[..., None] * w, axis=-1)
            return (h > 0) & (h < length) & (radial < r0 + (r1 - r0) * h / length)
        return shape, inside
    if kind == "torus":
        R = draw(floats(0.5, 1.5))
        r = draw(floats(0.05, 0.45)) * R

        def inside(p):
            q = np.sqrt(p[..., 0] ** 2 + p[..., 2] ** 2) - R
            return q ** 2 + p[..., 1] ** 2 < r * r
        return Torus(R, r), inside
    n, dist = draw(unit_vectors()), draw(floats(-1.5, 1.5))
    return Plane(n, dist), lambda p: p @ n < dist


@st.composite
def transforms(draw, steps=None):
    """A random chain of translate / rotate / non-uniform (possibly mirroring) scale / shear."""
    n = draw(st.integers(1, 4)) if steps is None else steps
    t = Transform()
    for _ in range(n):
        kind = draw(st.sampled_from(["translate", "rotate", "scale", "shear"]))
        if kind == "translate":
            step = Transform.translate(draw(vec(-1, 1)))
        elif kind == "rotate":
            step = Transform.rotate(draw(vec(-180, 180)))
        elif kind == "scale":
            s = np.array([draw(floats(0.4, 2.5)) * draw(st.sampled_from([1, 1, -1])) for _ in range(3)])
            step = Transform.scale(s)
        else:
            m = np.eye(3) + np.array([[0, draw(floats(-0.8, 0.8)), draw(floats(-0.8, 0.8))],
                                      [draw(floats(-0.8, 0.8)), 0, 0], [0, 0, 0]])
            assume(abs(np.linalg.det(m)) > 0.2)
            step = Transform.from_pov_matrix(list(m.T.ravel()) + [0, 0, 0])
        t = t.then(step)
    return t


# ---------------------------------------------------------------- the sampled reference

def membership_from(iv: Intervals, ts):
    """(N, S) inside flags at parameters ``ts`` from an interval list (parity from -inf)."""
    t = np.where(np.isfinite(iv.t), iv.t, np.inf)
    count = (t[:, None, :] < ts[None, :, None]).sum(axis=2)
    return iv.inside_at_start[:, None] ^ (count % 2 == 1)


def near_any(ts, points, radius):
    """(N, S): samples within ``radius`` of any of each ray's ``points`` (N, K), inf ignored."""
    if points.shape[1] == 0:
        return np.zeros((points.shape[0], len(ts)), bool)
    return (np.abs(ts[None, :, None] - points[:, None, :]) <= radius).any(axis=2)


def reference_flips(inside, ts):
    """Each ray's sampled crossings (midpoints of flips), padded with inf."""
    change = inside[:, 1:] != inside[:, :-1]
    mids = 0.5 * (ts[1:] + ts[:-1])
    width = max(1, int(change.sum(axis=1).max()))
    out = np.full((len(inside), width), np.inf)
    for i in range(len(inside)):
        found = mids[change[i]]
        out[i, :len(found)] = found
    return out


def assert_agrees_with_sampling(iv: Intervals, inside_fn, o, d):
    """The interval lists ``iv`` of rays (o, d) match membership sampled along them.

    A sample only counts where it is more than two steps from every crossing,
    the tracer's and the sampled ones (tangent slivers are below the
    sampling's resolution either way).
    """
    ts = np.linspace(-SPAN, SPAN, SAMPLES)
    points = o[:, None, :] + ts[None, :, None] * d[:, None, :]
    truth = inside_fn(points)
    ours = membership_from(iv, ts)
    ignore = near_any(ts, np.where(np.isfinite(iv.t), iv.t, np.inf), 2 * STEP)
    ignore |= near_any(ts, reference_flips(truth, ts), 2 * STEP)
    bad = (truth != ours) & ~ignore
    if bad.any():
        i = int(np.nonzero(bad.any(axis=1))[0][0])
        wrong = ts[bad[i]]
        raise AssertionError(
            f"ray {i}: o={o[i].tolist()} d={d[i].tolist()}: the tracer says "
            f"{'inside' if ours[i][bad[i]][0] else 'outside'} on t in [{wrong.min():.4f}, {wrong.max():.4f}] "
            f"({bad[i].sum()} samples); tracer crossings {iv.t[i][np.isfinite(iv.t[i])].tolist()}, "
            f"start inside {bool(iv.inside_at_start[i])}; sampled crossings "
            f"{[x for x in reference_flips(truth[i:i + 1], ts)[0] if np.isfinite(x)]}")


def assert_hit_is_first_crossing(node, o, d, tmin=1e-6):
    """``hit`` reports the first crossing after tmin of the same interval list, with a finite normal."""
    iv = node.intervals(o, d)
    h = node.hit(o, d, tmin, np.inf)
    t = np.where(np.isfinite(iv.t) & (iv.t > tmin), iv.t, np.inf)
    first = t.min(axis=1) if t.shape[1] else np.full(len(o), np.inf)
    assert np.array_equal(np.isfinite(h.t), np.isfinite(first))
    found = np.isfinite(first)
    np.testing.assert_allclose(h.t[found], first[found], rtol=1e-9, atol=1e-9)
    assert np.all(np.isfinite(h.normal[found]))
    assert np.all(np.linalg.norm(h.normal[found], axis=1) > 0)


# ---------------------------------------------------------------- primitives

@PROFILE
@given(primitives(), rays())
def test_primitive_crossings_agree_with_sampled_membership(prim, ray):
    shape, inside = prim
    o, d = ray
    assert_agrees_with_sampling(shape.intervals(o, d), inside, o, d)
    assert_hit_is_first_crossing(shape, o, d)


@PROFILE
@given(primitives(), transforms(), rays())
def test_transformed_primitives_agree_with_sampled_membership(prim, t, ray):
    shape, inside = prim
    o, d = ray
    moved = shape.clone().transformed(t)
    world_inside = lambda p: inside(t.inverse_point(p))
    assert_agrees_with_sampling(moved.intervals(o, d), world_inside, o, d)
    assert_hit_is_first_crossing(moved, o, d)


@PROFILE
@given(primitives(), transforms(), transforms(), rays())
def test_nested_instances_agree_with_sampled_membership(prim, t1, t2, ray):
    shape, inside = prim
    o, d = ray
    inner = Instance(shape, transform=t1)
    outer = Instance(inner, transform=t2)
    world_inside = lambda p: inside(t1.inverse_point(t2.inverse_point(p)))
    assert_agrees_with_sampling(outer.intervals(o, d), world_inside, o, d)
    assert_hit_is_first_crossing(outer, o, d)


@PROFILE
@given(vec(-1, 1), unit_vectors(), floats(0.3, 1.5), floats(0.0, 0.9), transforms(), rays())
def test_disc_crossings_agree_with_sampled_plane_height(center, normal, radius, hole_frac, t, ray):
    """A disc's crossings with a surface (not GHOST) are where the plane's height changes sign on the
    annulus (its solid is the half-space behind it: tests/test_surfaces_in_csg.py)."""
    hole = hole_frac * radius
    disc = Disc(center, normal, radius, hole).transformed(t)
    o, d = ray
    ts = np.linspace(-SPAN, SPAN, SAMPLES)
    local = t.inverse_point(o[:, None, :] + ts[None, :, None] * d[:, None, :])
    height = (local - center) @ normal
    got = disc.intervals(o, d).visible_t()
    for i in range(len(o)):
        flips = np.nonzero(np.sign(height[i, 1:]) != np.sign(height[i, :-1]))[0]
        expected = []
        for k in flips:
            # the crossing inside this step, by linear interpolation of the (affine) height
            s = ts[k] + (ts[k + 1] - ts[k]) * height[i, k] / (height[i, k] - height[i, k + 1])
            q = t.inverse_point(o[i] + s * d[i])
            r = np.linalg.norm((q - center) - ((q - center) @ normal) * normal)
            if abs(r - radius) < 1e-6 or abs(r - hole) < 1e-6:
                assume(False)                     # on the rim: either answer is right
            if hole <= r <= radius:
                expected.append(s)
        found = sorted(set(x for x in got[i] if np.isfinite(x)))
        assert len(found) == len(expected), (o[i], d[i], found, expected)
        np.testing.assert_allclose(found, expected, rtol=1e-7, atol=1e-7)


# ---------------------------------------------------------------- torus vs mpmath

def torus_roots_mp(o, d, R, r, digits=50):
    """Real roots of the torus quartic along o + t d, by mpmath at ``digits`` digits.

    Returns (real roots sorted, smallest |imaginary part| among the complex ones).
    mpmath is a test dependency (pyproject's ``test`` extra).
    """
    import mpmath

    with mpmath.workdps(digits):
        ox, oy, oz = (mpmath.mpf(float(x)) for x in o)
        dx, dy, dz = (mpmath.mpf(float(x)) for x in d)
        R2, r2 = mpmath.mpf(float(R)) ** 2, mpmath.mpf(float(r)) ** 2
        # |p|^2 + R^2 - r^2 = a t^2 + b t + c ; x^2 + z^2 = e t^2 + f t + g
        a, b, c = dx * dx + dy * dy + dz * dz, 2 * (ox * dx + oy * dy + oz * dz), ox * ox + oy * oy + oz * oz + R2 - r2
        e, f, g = dx * dx + dz * dz, 2 * (ox * dx + oz * dz), ox * ox + oz * oz
        coeffs = [a * a, 2 * a * b, b * b + 2 * a * c - 4 * R2 * e, 2 * b * c - 4 * R2 * f, c * c - 4 * R2 * g]
        try:
            roots = mpmath.polyroots(coeffs[::-1], maxsteps=200, extraprec=200, asc=True)
        except TypeError:                  # mpmath < 1.4: descending order only
            roots = mpmath.polyroots(coeffs, maxsteps=200, extraprec=200)
    real, imag = [], []
    for z in roots:
        if abs(mpmath.im(z)) < mpmath.mpf(10) ** (-digits // 2):
            real.append(float(mpmath.re(z)))
        else:
            imag.append(float(abs(mpmath.im(z))))
    return sorted(real), (min(imag) if imag else np.inf)


@st.composite
def torus_rays(draw):
    """A torus (thin ones included) and a ray from near or far (up to 1000 units) aimed near it."""
    R = draw(floats(0.5, 10.0))
    r = R * draw(st.sampled_from([0.3, 0.1, 0.01, 1e-4]))
    distance = draw(st.sampled_from([3.0, 30.0, 1000.0])) * R
    o = draw(unit_vectors()) * distance
    target = draw(vec(-1, 1)) * np.array([R + r, r, R + r])
    d = target - o
    return R, r, o, d / np.linalg.norm(d)


@PROFILE
@given(torus_rays())
def test_torus_crossings_agree_with_high_precision_roots(case):
    R, r, o, d = case
    exact, min_imag = torus_roots_mp(o, d, R, r)
    scale = r
    # a ray within a hair of tangency: the root count itself is ill-posed
    assume(min_imag > 1e-3 * scale)
    assume(all(b - a > 1e-3 * scale for a, b in zip(exact, exact[1:])))
    t, _, _ = Torus(R, r).crossings(o[None, :], d[None, :])
    got = sorted(x for x in t[0] if np.isfinite(x))
    assert len(got) == len(exact), (got, exact)
    # accuracy relative to the tube's size (the quartic is solved from the bounding sphere)
    np.testing.assert_allclose(got, exact, rtol=0, atol=1e-6 * scale + 1e-12 * np.linalg.norm(o))


# ---------------------------------------------------------------- CSG

@st.composite
def interval_lists(draw, n=RAYS):
    """Random interval lists: sorted crossings on a coarse grid (so ties happen) and a start flag."""
    width = draw(st.integers(0, 6))
    t = np.full((n, width), np.inf)
    for i in range(n):
        k = draw(st.integers(0, width))
        values = sorted(draw(st.lists(st.integers(-20, 20), min_size=k, max_size=k)))
        t[i, :k] = np.asarray(values, float) / 4
    start = np.array([draw(st.booleans()) for _ in range(n)])
    leaf = np.full((n, width), draw(st.integers(0, 1000)), np.int32)
    return Intervals(t, start, np.zeros((n, width, 3)), np.full((n, width), -1, np.int32),
                     np.zeros((n, width, 3)), leaf)


OPS = {"union": np.logical_or, "intersection": np.logical_and,
       "difference": lambda a, b: a & ~b}


@PROFILE
@given(st.sampled_from(sorted(OPS)), interval_lists(), interval_lists())
def test_combine_agrees_with_pointwise_membership(op, a, b):
    out = combine(op, a, b)
    # membership is exact between grid points: sample at the cell centres
    ts = (np.arange(-90, 90) + 0.5) / 8
    expected = OPS[op](membership_from(a, ts), membership_from(b, ts))
    assert np.array_equal(membership_from(out, ts), expected)
    assert np.array_equal(out.inside_at_start, OPS[op](a.inside_at_start, b.inside_at_start))
    # the result's crossings are sorted and are crossings of the operands
    with np.errstate(invalid="ignore"):             # inf - inf in the padding
        steps = np.diff(out.t, axis=1)
    assert np.all(steps[np.isfinite(out.t[:, 1:])] >= 0)
    both = np.concatenate([a.t, b.t], axis=1)
    for i in range(len(out.t)):
        assert set(out.t[i][np.isfinite(out.t[i])]) <= set(both[i][np.isfinite(both[i])])


@PROFILE
@given(st.sampled_from(["union", "merge", "intersection", "difference"]),
       st.lists(st.tuples(primitives(), transforms(steps=1)), min_size=2, max_size=3), rays())
def test_csg_nodes_agree_with_sampled_membership(op, items, ray):
    o, d = ray
    children, insides = [], []
    for (shape, inside), t in items:
        children.append(shape.clone().transformed(t))
        insides.append((lambda f, tt: (lambda p: f(tt.inverse_point(p))))(inside, t))
    node = {"union": Union, "merge": Merge, "intersection": Intersection, "difference": Difference}[op](children)

    def inside(p):
        flags = [f(p) for f in insides]
        if op in ("union", "merge"):
            return np.logical_or.reduce(flags)
        if op == "intersection":
            return np.logical_and.reduce(flags)
        return flags[0] & ~np.logical_or.reduce(flags[1:])
    iv = node.local_intervals(o, d) if op == "union" else node.intervals(o, d)
    assert_agrees_with_sampling(iv, inside, o, d)
    if op == "union":
        # a union's hit is its nearest child's (inner surfaces count), by a bounded search
        h = node.hit(o, d, 1e-6, np.inf)
        child_first = np.min([c.hit(o, d, 1e-6, np.inf).t for c in children], axis=0)
        np.testing.assert_allclose(h.t, child_first, rtol=1e-9)
    else:
        assert_hit_is_first_crossing(node, o, d)


# ---------------------------------------------------------------- transforms

@PROFILE
@given(transforms(), st.lists(vec(-5, 5), min_size=1, max_size=8).map(np.array))
def test_transform_chains_round_trip(t, points):
    for product in (t.then(t.inverted()), t.inverted().then(t)):
        np.testing.assert_allclose(product.matrix, np.eye(4), atol=1e-9)
    np.testing.assert_allclose(t.matrix @ t.inverse, np.eye(4), atol=1e-9)
    np.testing.assert_allclose(t.inverse_point(t.point(points)), points, atol=1e-9)
    np.testing.assert_allclose(t.point(t.inverse_point(points)), points, atol=1e-9)
    np.testing.assert_allclose(t.inverse_vector(t.vector(points)), points, atol=1e-9)


@PROFILE
@given(transforms(), transforms(), st.lists(vec(-5, 5), min_size=1, max_size=8).map(np.array))
def test_composition_applies_in_order(t1, t2, points):
    np.testing.assert_allclose(t1.then(t2).point(points), t2.point(t1.point(points)), atol=1e-9)
    np.testing.assert_allclose(t1.then(t2).inverse_point(points), t1.inverse_point(t2.inverse_point(points)), atol=1e-9)


@PROFILE
@given(transforms(), unit_vectors(), unit_vectors())
def test_normals_stay_perpendicular_to_transformed_tangents(t, n, helper):
    tangent = np.cross(n, helper)
    assume(np.linalg.norm(tangent) > 0.1)
    tangent /= np.linalg.norm(tangent)
    tn = t.normal(n[None, :])[0]
    tt = t.vector(tangent[None, :])[0]
    cos = abs(tn @ tt) / (np.linalg.norm(tn) * np.linalg.norm(tt))
    assert cos < 1e-9
    # and the transformed normal points to the same side as the transformed normal direction
    assert tn @ t.vector(n[None, :])[0] > 0
