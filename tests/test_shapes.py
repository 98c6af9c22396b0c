"""Each primitive's crossings agree with point membership sampled along the ray."""
import numpy as np
import pytest

from tracer import Transform
from tracer.shapes import Box, Cone, Cylinder, Plane, Quadric, Sphere, Torus, Disc


def inside_sphere(p):
    return np.linalg.norm(p - [0.3, -0.2, 0.1], axis=-1) < 1.2


def inside_box(p):
    return np.all((p > [-1, -0.5, -0.7]) & (p < [1, 0.5, 0.9]), axis=-1)


def inside_plane(p):
    # POV-Ray normalises the normal but not the distance
    return p @ (np.array([1.0, 2, 0]) / np.sqrt(5)) < 0.5


def inside_cylinder(p):
    # axis along y from -1 to 1, radius 0.8
    return (p[..., 0] ** 2 + p[..., 2] ** 2 < 0.64) & (np.abs(p[..., 1]) < 1)


def inside_cone(p):
    h = p[..., 1] + 1  # 0..2
    r = 1.0 + (0.2 - 1.0) * h / 2
    return (h > 0) & (h < 2) & (p[..., 0] ** 2 + p[..., 2] ** 2 < r ** 2)


def inside_torus(p):
    q = np.sqrt(p[..., 0] ** 2 + p[..., 2] ** 2) - 1.0
    return q ** 2 + p[..., 1] ** 2 < 0.3 ** 2


def inside_ellipsoid(p):
    return (p[..., 0] / 1.5) ** 2 + p[..., 1] ** 2 + (p[..., 2] / 0.7) ** 2 < 1


def inside_paraboloid(p):
    # y > x^2 + z^2 - 1: unbounded, so many rays start inside
    return p[..., 0] ** 2 + p[..., 2] ** 2 - p[..., 1] - 1 < 0


SHAPES = {
    "quadric_ellipsoid": (lambda: Quadric((1 / 2.25, 1, 1 / 0.49), (0, 0, 0), (0, 0, 0), -1), inside_ellipsoid),
    "quadric_paraboloid": (lambda: Quadric((1, 0, 1), (0, 0, 0), (0, -1, 0), -1), inside_paraboloid),
    "sphere": (lambda: Sphere((0.3, -0.2, 0.1), 1.2), inside_sphere),
    "box": (lambda: Box((-1, -0.5, -0.7), (1, 0.5, 0.9)), inside_box),
    "plane": (lambda: Plane((1, 2, 0), 0.5), inside_plane),
    "cylinder": (lambda: Cylinder((0, -1, 0), (0, 1, 0), 0.8), inside_cylinder),
    "cone": (lambda: Cone((0, -1, 0), 1.0, (0, 1, 0), 0.2), inside_cone),
    "torus": (lambda: Torus(1.0, 0.3), inside_torus),
}


def random_rays(n, seed=0):
    rng = np.random.default_rng(seed)
    o = rng.uniform(-3, 3, (n, 3))
    target = rng.uniform(-1, 1, (n, 3))
    return o, target - o


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_crossings_match_membership(name):
    """Sampled along each ray, a point is inside exactly when an odd number of crossings precede it."""
    make, inside = SHAPES[name]
    shape = make()
    o, d = random_rays(2000)
    iv = shape.intervals(o, d)
    s = np.linspace(-2, 3, 1001) + 1e-4
    pts = o[:, None, :] + s[None, :, None] * d[:, None, :]
    expect = inside(pts)
    before = (iv.t[:, None, :] < s[None, :, None]).sum(axis=2)
    got = iv.inside_at_start[:, None] ^ (before % 2 == 1)
    # samples within a hair of a crossing may disagree by rounding; allow a tiny fraction
    assert np.mean(got != expect) < 1e-4


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_hit_is_first_crossing_and_normal_is_outward(name):
    """hit() returns the nearest crossing ahead; its normal points out of the solid."""
    make, inside = SHAPES[name]
    shape = make()
    o, d = random_rays(2000, seed=1)
    h = shape.hit(o, d, 1e-6, np.inf)
    iv = shape.intervals(o, d)
    t_ahead = np.where(iv.t > 1e-6, iv.t, np.inf).min(axis=1)
    np.testing.assert_allclose(h.t, t_ahead)
    ok = np.isfinite(h.t)
    p = o[ok] + h.t[ok, None] * d[ok]
    n = h.normal[ok] / np.linalg.norm(h.normal[ok], axis=1)[:, None]
    outside = inside(p + 1e-5 * n)
    inner = inside(p - 1e-5 * n)
    assert np.mean(~outside & inner) > 0.99


def test_transformed_shape_keeps_t():
    """A scaled, rotated sphere (an ellipsoid) is hit at the same t as the analytic ellipsoid."""
    s = Sphere((0, 0, 0), 1).transformed(Transform.scale((2, 1, 0.5)).then(Transform.rotate((0, 0, 30))))
    o, d = random_rays(500, seed=3)
    h = s.hit(o, d, 1e-9, np.inf)
    ok = np.isfinite(h.t)
    assert ok.sum() > 50
    p = o[ok] + h.t[ok, None] * d[ok]
    q = Transform.rotate((0, 0, 30)).inverse_point(p) / [2, 1, 0.5]
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-9)


def test_disc_and_hole():
    disc = Disc((0, 0, 0), (0, 1, 0), 1.0, 0.5)
    o = np.array([[0.0, 1, 0], [0.7, 1, 0], [1.2, 1, 0]])
    d = np.array([[0.0, -1, 0]] * 3)
    h = disc.hit(o, d, 1e-9, np.inf)
    assert np.isinf(h.t[0]) and h.t[1] == pytest.approx(1.0) and np.isinf(h.t[2])


def test_thin_torus_from_far_away():
    """torus{10, 0.001} seen from 1000 units: every ray aimed at the tube's centre line hits it."""
    torus = Torus(10.0, 0.001)
    angles = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    targets = np.stack([10 * np.cos(angles), np.zeros_like(angles), 10 * np.sin(angles)], axis=1)
    o = np.broadcast_to([0.0, 1000.0, -300.0], targets.shape).copy()
    h = torus.hit(o, targets - o, 1e-9, np.inf)
    assert np.isfinite(h.t).all()
    p = o + h.t[:, None] * (targets - o)
    assert np.abs(np.linalg.norm(p - targets, axis=1)).max() < 0.0011
