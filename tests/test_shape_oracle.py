"""Each primitive's kernel math (its module in tracer/shapes, compiled) against the numpy oracle.

The oracle (tests/oracles/shapes.py) is a second, array-at-a-time reading of the same
formulas; the compiled primitives must give the same crossings (to rounding), the same
inside-at-start flags, the same surface parts and parallel normals, for random rays from
inside, outside and along the axes.
"""
import numpy as np
import pytest

from tracer.shapes import KEYWORDS, Box, Cone, Cylinder, Disc, Plane, Quadric, Sphere, Torus

from oracles import shapes as oracle

SHAPES = {
    "sphere": Sphere((0, 0, 0), 1.0),
    "box": Box((-1, -0.5, -2), (1.5, 0.5, 1)),
    "plane": Plane((0.3, 1, -0.2), 0.4),
    "cone": Cone((0, 0, 0), 1.0, (0, 0, 2), 0.3),
    "cylinder": Cylinder((0, 0, 0), (0, 0, 1.5), 0.7),
    "disc": Disc((0, 0, 0), (0, 0, 1), 1.0, 0.3),
    "quadric": Quadric((1, -1, 1), (0.2, 0, 0), (0, 0.3, 0), -0.5),
    "torus": Torus(1.0, 0.3),
}


def _rays(seed, n=4000):
    rng = np.random.default_rng(seed)
    o = rng.normal(0, 2.5, (n, 3))
    d = rng.normal(0, 1, (n, 3))
    # some rays along the axes and through the origin: the degenerate cases
    d[: n // 10] = np.eye(3)[rng.integers(0, 3, n // 10)] * rng.choice([-1, 1], (n // 10, 1))
    o[n // 10: n // 5] = 0.0
    return o, d


# tested on their own: the superellipsoid against its implicit function
# (test_superellipsoid.py), the polynomial surfaces against numpy's roots and the
# primitives they can be written as (test_polynomial.py), the blob against its sampled
# field (test_blob.py), prism, lathe, sor, text glyphs, meshes, polygons, bicubic patches
# (test_bicubic_patch.py), the ovus (test_ovus.py), the lemon (test_lemon.py) and the sphere sweep
# (test_sphere_sweep.py) in their own files
OWN_TESTS = {"superellipsoid", "poly", "cubic", "quartic", "blob", "prism", "lathe", "sor", "glyph", "mesh",
             "mesh2", "polygon", "bicubic_patch", "ovus", "lemon", "sphere_sweep",
             "julia_fractal"}      # tests/test_julia_kernels.py, against tests/oracles/julia.py


def test_every_registered_primitive_has_an_oracle():
    assert set(KEYWORDS) - OWN_TESTS <= set(oracle.CROSSINGS)


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_crossings_match_the_oracle(name):
    shape = SHAPES[name]
    o, d = _rays(sum(map(ord, name)))
    t, start, part = shape.crossings(o, d)
    want_t, want_start, want_part = oracle.CROSSINGS[name](shape, o, d)
    width = min(t.shape[1], want_t.shape[1])
    assert np.all(~np.isfinite(t[:, width:])) and np.all(~np.isfinite(want_t[:, width:]))
    finite = np.isfinite(want_t[:, :width])
    assert np.array_equal(np.isfinite(t[:, :width]), finite)
    assert np.allclose(t[:, :width][finite], want_t[:, :width][finite], rtol=1e-9, atol=1e-9)
    assert np.array_equal(start, want_start)
    assert np.array_equal(part[:, :width][finite], want_part[:, :width][finite])


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_normals_match_the_oracle(name):
    shape = SHAPES[name]
    o, d = _rays(7 + sum(map(ord, name)))
    t, _, part = oracle.CROSSINGS[name](shape, o, d)
    rows, cols = np.nonzero(np.isfinite(t))
    p = o[rows] + t[rows, cols, None] * d[rows]
    got = shape.local_normal(p, part[rows, cols])
    want = oracle.NORMALS[name](shape, p, part[rows, cols])
    unit = lambda v: v / np.linalg.norm(v, axis=1, keepdims=True)
    assert len(p) > 100
    assert np.allclose(unit(got), unit(want), atol=1e-9)
