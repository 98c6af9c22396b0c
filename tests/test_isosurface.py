"""Isosurface root finding and normals.

Expected hit positions were measured with POV-Ray 3.7.0.10's ``trace()`` on the
same isosurfaces (the search lands on a grid of tmin + j (tmax - tmin) / 2^k).
"""
import numpy as np
import pytest

from tracer import Transform
from tracer.functions import Function
from tracer.functions.internal import formula
from tracer.shapes.isosurface import Isosurface


def fn(text):
    return Function(("x", "y", "z"), formula(text))


def ray_x(x0=-5.0, y=0.1, z=0.2):
    return np.array([[x0, y, z]]), np.array([[1.0, 0, 0]])


@pytest.mark.parametrize("kw, expected_x", [
    ({}, 0.30078125),
    ({"accuracy": 0.01}, 0.3046875),
    ({"threshold": 0.1}, 0.2001953125),
])
def test_hits_land_where_povray_puts_them(kw, expected_x):
    iso = Isosurface(fn("0.3 - x"), **kw)
    o, d = ray_x()
    h = iso.hit(o, d, 1e-4, np.inf)
    assert o[0, 0] + h.t[0] == pytest.approx(expected_x, abs=1e-12)


def test_scaled_isosurface_keeps_world_accuracy():
    iso = Isosurface(fn("0.3 - x")).transformed(Transform.scale((2, 1, 1)))
    o, d = ray_x()
    assert o[0, 0] + iso.hit(o, d, 1e-4, np.inf).t[0] == pytest.approx(0.6005859375, abs=1e-12)


def test_too_low_max_gradient_loses_the_surface_and_robust_mode_finds_it():
    """-3x with max_gradient 0.1: POV-Ray prunes everything; interval arithmetic does not."""
    o, d = ray_x()
    lossy = Isosurface(fn("0.3 - x"), max_gradient=0.1)
    assert np.isinf(lossy.hit(o, d, 1e-4, np.inf).t[0])
    robust = Isosurface(fn("0.3 - x"), max_gradient=0.1, robust=True)
    assert o[0, 0] + robust.hit(o, d, 1e-4, np.inf).t[0] == pytest.approx(0.3, abs=2e-3)


def test_gradient_found_is_reported():
    iso = Isosurface(fn("-3*x"), max_gradient=1.1)
    rng = np.random.default_rng(0)
    o = np.column_stack([np.full(50, -5.0), rng.uniform(-0.9, 0.9, (50, 2))])
    iso.hit(o, np.tile([1.0, 0, 0], (50, 1)), 1e-4, np.inf)
    assert iso.gradient_found == pytest.approx(3.0, rel=1e-9)


def test_container_face_is_the_surface_where_the_function_is_negative():
    """function { x } is negative on the face x = -1: closed shows that face, open does not."""
    o, d = ray_x()
    closed = Isosurface(fn("x"))
    h = closed.hit(o, d, 1e-4, np.inf)
    assert o[0, 0] + h.t[0] == pytest.approx(-1.0)
    np.testing.assert_allclose(h.normal[0] / np.linalg.norm(h.normal[0]), [-1, 0, 0])
    opened = Isosurface(fn("x"), open=True)
    assert o[0, 0] + opened.hit(o, d, 1e-4, np.inf).t[0] == pytest.approx(0.0009765625)


def test_three_normal_methods_on_a_sphere():
    """Forward and central differences approach the exact normal; exact is exact."""
    p = np.array([[0.6, 0.0, 0.8], [0.0, -1.0, 0.0], [0.48, 0.6, 0.64]])
    exact_normal = p / np.linalg.norm(p, axis=1)[:, None]
    errors = {}
    for method in ("forward", "central", "exact"):
        iso = Isosurface(fn("x*x + y*y + z*z - 1"), normal=method, accuracy=1e-3)
        n = iso.gradient(p)
        errors[method] = np.abs(n - exact_normal).max()
    assert errors["exact"] < 1e-12
    assert errors["central"] < 1e-6 < errors["forward"] < 1e-3


def test_intervals_in_csg_close_inside_the_container():
    """With max_trace 1 the solid still yields a closed interval (entry, container exit)."""
    iso = Isosurface(fn("x*x + y*y + z*z - 0.25"))
    o, d = ray_x(y=0.0, z=0.0)
    iv = iso.intervals(o, d)
    t = iv.t[0][np.isfinite(iv.t[0])]
    assert len(t) == 2 and o[0, 0] + t[0] == pytest.approx(-0.5, abs=2e-3) and o[0, 0] + t[1] == pytest.approx(1.0)


@pytest.mark.parametrize("kernels", [True, False])
def test_rays_parallel_to_the_container_faces_outside_them_miss(monkeypatch, kernels):
    """A ray along x above the box sees no surface, though the function (a half-space) is negative
    there: the container bounds it (once a slab with zero direction was taken as all of space)."""
    from tracer import compiled
    from tracer.flat import FlatPrimitives, split_flat
    iso = Isosurface(Function(("x", "y", "z"), formula("y - 5")), corner1=(-1, -1, -1), corner2=(1, 1, 1))
    o = np.array([[-3.0, 2.0, 0.0], [-3.0, 0.0, 0.0]])
    d = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    if kernels:
        hit = FlatPrimitives(split_flat([iso])[0], compiled.load()).hit(o, d, 1e-4, 1e7)
    else:
        monkeypatch.setenv("POVC_KERNELS", "numpy")
        hit = iso.hit(o, d, 1e-4, 1e7)
        monkeypatch.delenv("POVC_KERNELS")
    # above the box: nothing; through it: the wall where the function is negative, at x = -1
    assert not hit.found[0]
    assert hit.found[1] and hit.t[1] == pytest.approx(2.0)


@pytest.mark.parametrize("text, kw", [
    ("x*x + y*y + z*z - 0.7 + 0.2*sin(9*x)", {}),
    ("x*x + y*y + z*z - 0.7 + 0.2*sin(9*x)", {"robust": True, "max_gradient": 0.5}),
    ("0.3 - x", {"robust": True, "max_gradient": 0.1}),
    ("abs(x) - 0.4 + 0.3*cos(7*y)", {"open": True, "max_gradient": 4}),
])
def test_search_equals_the_numpy_oracle(text, kw):
    """The kernels' bookkeeping (Lipschitz or robust, closed or open) finds the numpy oracle's roots, to the
    bit, on rays from every side, and measures the same steepest slope."""
    from oracles.isosurface_search import find_root
    iso = Isosurface(fn(text), **kw)
    rng = np.random.default_rng(3)
    o = rng.uniform(-3, 3, (300, 3))
    d = rng.normal(size=(300, 3)) - o * 0.3
    t1, t2 = np.zeros(300), np.full(300, 8.0)
    sign = np.where(rng.random(300) < 0.2, -1.0, 1.0)
    found, t = iso._find_root(o, d, t1, t2, sign)
    want_found, want_t, want_gradient = find_root(iso, o, d, t1, t2, sign)
    assert found.any() and not found.all()
    assert np.array_equal(found, want_found) and np.array_equal(t, want_t)
    assert iso.gradient_found == want_gradient
