"""Polynomial surfaces (tracer/shapes/polynomial.py) and POV-Ray's solver (tracer/polysolve.py).

The solver's roots are checked against numpy's eigenvalue roots; the surfaces against
primitives they can be written as (a torus as a quartic, a sphere as a poly of order 2),
crossing for crossing through the compiled batch path.
"""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer import polysolve
from tracer.shapes import Poly, Quartic, Sphere, Torus
from tracer.shapes.polynomial import BINOMIAL, term_count, term_index

from oracles import shapes as oracle

RNG = np.random.default_rng(7)


@pytest.mark.parametrize("order", [2, 3, 4, 5, 7])
@pytest.mark.parametrize("sturm", [False, True])
def test_solver_finds_the_roots_numpy_finds(order, sturm):
    for _ in range(100):
        roots = np.sort(RNG.uniform(0.5, 30.0, order))
        found = np.empty(polysolve.MAX_ORDER)
        n = polysolve.solve(np.poly(roots), order, sturm, 1e-4, found)
        assert n == order
        assert np.allclose(np.sort(found[:n]), roots, rtol=1e-6)


def test_sturm_finds_only_roots_in_front():
    # (t + 2)(t - 1)(t - 3)(t - 5)(t - 8): Sturm's search is over [0, 1e7]
    found = np.empty(polysolve.MAX_ORDER)
    n = polysolve.solve(np.poly([-2.0, 1.0, 3.0, 5.0, 8.0]), 5, True, 1e-4, found)
    assert np.allclose(np.sort(found[:n]), [1, 3, 5, 8])


def test_closed_forms_on_no_real_roots():
    found = np.empty(4)
    assert polysolve.solve(np.array([1.0, 0.0, 1.0]), 2, False, 1e-4, found) == 0            # t^2 + 1
    assert polysolve.solve(np.array([1.0, 0.0, 2.0, 0.0, 1.0]), 4, False, 1e-4, found) == 0  # (t^2+1)^2


def test_a_quartic_with_coefficients_far_apart_goes_to_sturm():
    assert polysolve.difficult(np.array([1.0, 0.0, 0.0, 0.0, 1e-13]), 0, 4)
    assert not polysolve.difficult(np.array([1.0, 2.0, 3.0, 4.0, 5.0]), 0, 4)


def test_binomial_table():
    assert BINOMIAL[0, 0] == 1 and BINOMIAL[35, 17] == 4537567650
    assert np.all(BINOMIAL[1:, 1:] == BINOMIAL[:-1, :-1] + BINOMIAL[:-1, 1:])


def test_terms_in_povray_order():
    assert term_count(4) == 35 and term_count(2) == 10
    order2 = [(2, 0, 0), (1, 1, 0), (1, 0, 1), (1, 0, 0), (0, 2, 0), (0, 1, 1), (0, 1, 0), (0, 0, 2), (0, 0, 1),
              (0, 0, 0)]
    assert [term_index(2, *p) for p in order2] == list(range(10))


def _rays(n=400, spread=4.0):
    o = RNG.uniform(-6, 6, (n, 3)) + np.array([0, 0, -12.0])
    target = RNG.uniform(-spread, spread, (n, 3))
    return o, target - o


@pytest.mark.parametrize("sturm", [False, True])
def test_quartic_torus_crosses_where_the_torus_does(sturm):
    o, d = _rays()
    torus_t, _, _ = Torus(3.0, 1.0).crossings(o, d)
    quartic_t, start, _ = Quartic(oracle.torus_quartic(3.0, 1.0), sturm=sturm).crossings(o, d)
    hit = np.isfinite(torus_t[:, 0])
    assert hit.sum() > 50 and not start.any()
    assert np.array_equal(np.isfinite(quartic_t), np.isfinite(torus_t))
    assert np.allclose(quartic_t[hit], torus_t[hit], rtol=1e-6, equal_nan=True)


def test_poly_sphere_crosses_and_faces_as_the_sphere():
    o, d = _rays(spread=1.5)
    sphere = Sphere((0, 0, 0), 1.0)         # (in its own space, a sphere is the unit sphere)
    poly = Poly(2, [1, 0, 0, 0, 1, 0, 0, 1, 0, -1])
    st, _, _ = sphere.crossings(o, d)
    pt, _, part = poly.crossings(o, d)
    hit = np.isfinite(st[:, 0])
    assert hit.sum() > 50
    assert np.allclose(pt[hit], st[hit])
    p = o[hit] + pt[hit, :1] * d[hit]
    n = poly.local_normal(p, part[hit, 0])
    assert np.allclose(n / np.linalg.norm(n, axis=1)[:, None], p)


def test_crossings_start_inside_when_the_origin_is_inside():
    o = np.zeros((1, 3))
    d = np.array([[0.0, 0.0, 1.0]])
    t, start, _ = Poly(2, [1, 0, 0, 0, 1, 0, 0, 1, 0, -4]).crossings(o, d)
    assert start[0] and t[0, 0] == pytest.approx(2.0) and np.isinf(t[0, 1])


def test_sdl_quartic_and_polynomial(tmp_path):
    scene = tmp_path / "p.pov"
    scene.write_text("""
        quartic { <1,0,0,0, 0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, 1,0,0,0,0,0,0,0,0,0, 1,0,0,0,-1> sturm }
        polynomial { 2, xyz(2,0,0): 1, xyz(0,2,0): 1, xyz(0,0,2): 1, xyz(0,0,0): -1 }
        cubic { <1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,-3,0,0,0,0> }""")
    objects = load_scene(str(scene)).objects
    quartic, sphere, cubic = objects
    assert quartic.order == 4 and quartic.sturm and quartic.coefficients[-1] == -1
    assert sphere.order == 2 and sphere.coefficients == [1, 0, 0, 0, 1, 0, 0, 1, 0, -1]
    assert cubic.order == 3 and not cubic.sturm


@pytest.mark.parametrize("text, message", [
    ("quartic { <1, 2, 3> }", "a polynomial of order 4 needs <35 coefficients>, found 3 values"),
    ("poly { 1, <1, 2, 3, 4> }", "the order of a poly must be a whole number from 2 to 35"),
    ("polynomial { 2, xyz(3, 0, 0): 1 }", "xyz(3, 0, 0) is not a term of a polynomial of order 2"),
    ("sphere { 0, 1 sturm }", "'sturm' applies only to poly"),
])
def test_sdl_errors_name_the_place(tmp_path, text, message):
    scene = tmp_path / "bad.pov"
    scene.write_text("\n" + text)
    with pytest.raises(SceneError) as e:
        load_scene(str(scene))
    assert message in str(e.value) and "bad.pov:2:" in str(e.value)
