"""superellipsoid { <e, n> }: the compiled kernels against a numpy oracle, and the scene against POV-Ray.

The oracle is written from the definition, not from the kernels: the implicit
function in its textbook form, sampled densely along each ray inside the box,
every sign change refined by bisection.  The kernels must report the same
crossings (to 1e-7) for rays from outside and inside, along the axes and the
cutting planes, for small and large exponents; their normals must be the
normalised gradient (by central differences); a difference with a sphere must
have the crossings the dense samples of both solids say.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import parse_text
from tracer.csg import Difference
from tracer.shapes import Sphere, Superellipsoid
from tracer.shapes import superellipsoid as kernels

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "44_superellipsoid.pov"

# rounded box, sphere, pillow, octahedron, star, near-cube, pinched both ways
EXPONENTS = [(0.2, 0.2), (1.0, 1.0), (1.0, 0.3), (2.0, 2.0), (2.6, 2.4), (0.05, 0.05), (3.0, 0.5), (0.5, 3.0)]
SAMPLES = 20000          # along each ray's span in the box (|x|,|y|,|z| <= 1.01)


def f(e, n, p):
    """(|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) - 1, negative inside."""
    x, y, z = np.abs(p[..., 0]), np.abs(p[..., 1]), np.abs(p[..., 2])
    return (x ** (2 / e) + y ** (2 / e)) ** (e / n) + z ** (2 / n) - 1


def oracle_crossings(e, n, o, d):
    """Every sign change of f along o + t d inside the box, refined by bisection."""
    with np.errstate(divide="ignore", invalid="ignore"):
        ta, tb = (-1.01 - o) / d, (1.01 - o) / d
    lo = np.nanmax(np.where(d != 0, np.minimum(ta, tb), -np.inf))
    hi = np.nanmin(np.where(d != 0, np.maximum(ta, tb), np.inf))
    if not lo < hi:
        return np.array([])
    t = np.linspace(lo, hi, SAMPLES)
    inside = f(e, n, o + t[:, None] * d) < 0
    roots = []
    for k in np.nonzero(inside[1:] != inside[:-1])[0]:
        a, b = t[k], t[k + 1]
        for _ in range(60):
            m = 0.5 * (a + b)
            if (f(e, n, o + m * d) < 0) == inside[k]:
                a = m
            else:
                b = m
        roots.append(0.5 * (a + b))
    return np.array(roots)


def rays(seed, n=300):
    """Random rays from outside, from inside, along the axes, in the cutting planes."""
    rng = np.random.default_rng(seed)
    o = rng.normal(0, 3, (n, 3))
    d = rng.normal(0, 1, (n, 3))
    q = n // 6
    o[:q] = rng.uniform(-0.3, 0.3, (q, 3))                        # from inside
    d[q:2 * q] = np.eye(3)[rng.integers(0, 3, q)] * rng.choice([-1, 1], (q, 1)) * 2.5   # along an axis
    o[q:2 * q] = rng.uniform(-1, 1, (q, 3)) * (1 - np.eye(3)[rng.integers(0, 3, q)])
    d[2 * q:3 * q, 1] = d[2 * q:3 * q, 0]                            # parallel to the plane x = y
    o[2 * q:3 * q, 1] = o[2 * q:3 * q, 0]                            # and in it
    # aimed at the box, so most rays hit
    aim = rng.uniform(-0.9, 0.9, (n, 3))
    d[3 * q:] = aim[3 * q:] - o[3 * q:]
    return o, d


def compare(shape, e, n, o, d):
    """The rows where the kernels' crossings differ from the oracle's, and the worst error."""
    t, start, _ = shape.crossings(o, d)
    assert not start.any()
    bad, worst = [], 0.0
    for r in range(len(o)):
        got = t[r][np.isfinite(t[r])]
        assert len(got) % 2 == 0 and np.all(np.diff(got) >= 0)
        want = oracle_crossings(e, n, o[r], d[r])
        if len(got) != len(want):
            bad.append(r)
            continue
        if len(got):
            worst = max(worst, float(np.max(np.abs(got - want) * np.linalg.norm(d[r]))))
    return bad, worst


@pytest.mark.parametrize("e,n", EXPONENTS)
def test_crossings_match_the_dense_oracle(e, n):
    shape = Superellipsoid((e, n))
    o, d = rays(int(100 * e + 10 * n))
    bad, worst = compare(shape, e, n, o, d)
    # a ray can graze the surface closer than the oracle's sampling or the kernels' search sees
    assert len(bad) <= 2, [(o[r], d[r]) for r in bad]
    assert worst < 1e-7


@pytest.mark.parametrize("e,n", EXPONENTS)
def test_first_crossing_is_the_first_listed_beyond_tmin(e, n):
    """The closest-hit kernel (``first``) and the CSG one (``crossings``) agree."""
    par = Superellipsoid((e, n)).parameter_row()
    o, d = rays(3 + int(10 * e), 120)
    ts, parts, scratch = np.empty(32), np.empty(32, np.int64), np.empty(4)
    touches = 0
    for r in range(len(o)):
        count, _ = kernels.crossings(par, 0, *o[r], *d[r], ts, parts)
        ahead = [t for t in ts[:count] if t > 1e-4] + [np.inf]
        t, _ = kernels.first(par, 0, *o[r], *d[r], 1e-4, np.inf, scratch)
        if t != pytest.approx(ahead[0], abs=1e-9):
            # first reports, as POV-Ray does, where the downhill search reaches f = 0 from one
            # side; crossings list such a touch only with the dip's way back out
            assert t < ahead[0] and abs(f(e, n, o[r] + t * d[r])) < 1e-6
            touches += 1
    assert touches <= 2


def test_rays_from_inside_cross_behind_and_ahead():
    shape = Superellipsoid((0.3, 0.6))
    o = np.zeros((3, 3))
    d = np.array([[1.0, 0, 0], [0, 0, -1.0], [0.3, -0.2, 0.9]])
    t, start, _ = shape.crossings(o, d)
    assert not start.any() and np.all(t[:, 0] < 0) and np.all(t[:, 1] > 0)
    assert t[0, 1] == pytest.approx(1.0, abs=1e-9) and t[1, 1] == pytest.approx(1.0, abs=1e-9)
    assert shape.hit(o, d, 1e-4, np.inf).t == pytest.approx(t[:, 1])


def test_tangent_and_grazing_rays():
    shape = Superellipsoid((1.0, 1.0))                   # the unit sphere
    o = np.array([[-5.0, 0, 1.0], [-5.0, 0, 0.999], [-5.0, 0, 1.001], [-5, 0.6, 0.8]])
    d = np.array([[1.0, 0, 0]] * 4)
    t, _, _ = shape.crossings(o, d)
    assert np.isfinite(t[1, :2]).all() and t[1, :2] == pytest.approx(5 + np.array([-1, 1]) * np.sqrt(1 - 0.999 ** 2))
    assert not np.isfinite(t[2]).any()
    assert np.sum(np.isfinite(t[0])) in (0, 2)          # touching: a zero-length pair or nothing
    assert np.sum(np.isfinite(t[3])) in (0, 2)          # tangent off the axes too
    # a short chord between two cutting planes: no sign change at the samples, found downhill
    o, d = np.array([[0.79850202, 1.23897753, -4.05704345]]), np.array([[-1.59950522, -0.50824177, 4.55726143]])
    t, _, _ = shape.crossings(o, d)
    assert t[0, :2] == pytest.approx(oracle_crossings(1.0, 1.0, o[0], d[0]), abs=1e-9)


@pytest.mark.parametrize("e,n", [(0.2, 0.2), (1.0, 1.0), (1.0, 0.3), (2.6, 2.4), (0.5, 3.0)])
def test_normals_are_the_gradient(e, n):
    shape = Superellipsoid((e, n))
    o, d = rays(11 + int(10 * n))
    t, _, part = shape.crossings(o, d)
    rows, cols = np.nonzero(np.isfinite(t))
    p = o[rows] + t[rows, cols, None] * d[rows]
    # the gradient is singular on the coordinate planes when an exponent 2/e, 2/n is below 1
    away = np.all(np.abs(p) > 1e-2, axis=1)
    p = p[away]
    got = shape.local_normal(p, part[rows, cols][away])
    got /= np.linalg.norm(got, axis=1, keepdims=True)
    h = 1e-7
    grad = np.stack([(f(e, n, p + h * u) - f(e, n, p - h * u)) / (2 * h) for u in np.eye(3)], axis=1)
    grad /= np.linalg.norm(grad, axis=1, keepdims=True)
    assert len(p) > 50
    assert np.abs(got - grad).max() < 1e-4


def test_difference_with_a_sphere():
    e, n = 0.3, 0.3
    ball = (np.array([0.6, 0.5, -0.4]), 0.8)
    node = Difference([Superellipsoid((e, n)), Sphere(*ball)])
    o, d = rays(5, 200)
    iv = node.intervals(o, d)
    for r in range(len(o)):
        # the oracle's crossings of each solid, merged: inside the superellipsoid, outside the ball
        oc = o[r] - ball[0]
        a, b, c = d[r] @ d[r], oc @ d[r], oc @ oc - ball[1] ** 2
        ball_t = (-b + np.array([-1, 1]) * np.sqrt(b * b - a * c)) / a if b * b > a * c else []
        events = sorted([(t, 0) for t in oracle_crossings(e, n, o[r], d[r])] + [(t, 1) for t in ball_t])
        inside, want = [False, False], []
        for t, which in events:
            before = inside[0] and not inside[1]
            inside[which] = not inside[which]
            if (inside[0] and not inside[1]) != before:
                want.append(t)
        assert not iv.inside_at_start[r]
        got = iv.t[r][np.isfinite(iv.t[r])]
        assert len(got) == len(want), r
        assert got == pytest.approx(want, abs=1e-7)
    # the closest hit of the difference, from the front, lands in the sphere's hollow
    h = node.hit(np.array([[0.6, 0.5, -5.0]]), np.array([[0.0, 0, 1]]), 1e-4, np.inf)
    assert h.t[0] == pytest.approx(5 - 0.4 + 0.8, abs=1e-9)


def test_sdl():
    (s, r) = parse_text("#declare S = superellipsoid { <0.25, 2> scale 2 }\n"
                        "object { S } superellipsoid { 0.5 translate x }", "s.pov").objects
    shape = s.target if hasattr(s, "target") else s
    assert isinstance(r, Superellipsoid) and (r.e, r.n) == (0.5, 0.5)
    assert r.parameters() == [4.0, 1.0, 4.0]
    assert (shape.e, shape.n) == (0.25, 2.0) and shape.parameters() == [8.0, 0.125, 1.0]


def test_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENE, 320, 240)
    m = difference_metrics(reference, ours)
    print("superellipsoid scene at 320x240:", m)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
