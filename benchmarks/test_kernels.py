"""Micro-benchmarks of povc's hot kernels (pytest-benchmark).

Run them (they are not part of the test suite, which only collects tests/):

    .venv/bin/python -m pytest benchmarks --benchmark-only
    .venv/bin/python -m pytest benchmarks --benchmark-only -k sphere      # one kernel
    .venv/bin/python -m pytest benchmarks --benchmark-only --benchmark-save=base   # then
    .venv/bin/python -m pytest benchmarks --benchmark-only --benchmark-compare     # compare

Each benchmark works on ``POVC_BENCH_RAYS`` rays or points (default one
million), so the reported mean is the time per million: 

* ``test_shape_hit[...]``: the closest-hit query (``Shape.hit``: transform
  to object space, crossings, first crossing in (tmin, tmax), normal) of
  sphere, box, torus, cone and isosurface, for rays from a sphere of radius 5
  aimed at points in the unit cube (most of them hit);
* ``test_shape_crossings[...]``: the crossings alone, in object space;
* ``test_function_eval``: a compiled ``tracer.functions.Function`` (sqrt,
  sin, products) on that many points, and ``test_function_compile``;
* ``test_compiled_hit[...]``: the compiled kernel's closest hit (``tracer/flat.py``) on the
  same rays, and on a classic CSG tree (box ∩ sphere − three rods);
* ``test_csg_combine[...]``: ``tracer.intervals.combine`` (union,
  intersection, difference) of two random interval lists of 2 and 4
  crossings per ray.
"""
import os

import numpy as np
import pytest

from tracer import Transform
from tracer.functions import Function
from tracer.functions.compile import compile_function
from tracer.functions.internal import formula
from tracer.intervals import Intervals, combine
from tracer.shapes import Box, Cone, Isosurface, Sphere, Torus

N = int(os.environ.get("POVC_BENCH_RAYS", 1_000_000))
BUMPY = "sqrt(x*x + y*y + z*z) - 0.8 + 0.1 * sin(8*x) * sin(8*y) * sin(8*z)"


def _rays(n=N, seed=0):
    rng = np.random.default_rng(seed)
    origin = rng.normal(size=(n, 3))
    origin *= 5.0 / np.linalg.norm(origin, axis=1, keepdims=True)
    target = rng.uniform(-0.8, 0.8, size=(n, 3))
    d = target - origin
    return origin, d / np.linalg.norm(d, axis=1, keepdims=True)


SHAPES = {
    "sphere": lambda: Sphere((0, 0, 0), 1.0),
    "box": lambda: Box((-1, -1, -1), (1, 1, 1)),
    "torus": lambda: Torus(0.8, 0.25).transformed(Transform.rotate((60, 30, 0))),
    "cone": lambda: Cone((0, -1, 0), 1.0, (0, 1, 0), 0.2),
    "isosurface": lambda: Isosurface(Function(("x", "y", "z"), formula(BUMPY)),
                                     corner1=(-1, -1, -1), corner2=(1, 1, 1),
                                     max_gradient=2.0),
}
# The isosurface's search is much slower per ray: time a tenth of the rays.
SCALE = {"isosurface": 10}


@pytest.fixture(scope="module")
def rays():
    return _rays()


@pytest.mark.parametrize("name", list(SHAPES))
def test_shape_hit(benchmark, rays, name):
    shape = SHAPES[name]()
    o, d = rays
    n = N // SCALE.get(name, 1)
    o, d = o[:n], d[:n]
    benchmark.extra_info["rays"] = n
    h = benchmark.pedantic(shape.hit, args=(o, d, 1e-4, 1e7), rounds=3, iterations=1,
                           warmup_rounds=1)
    assert np.isfinite(h.t).mean() > 0.1


@pytest.mark.parametrize("name", ["sphere", "box", "torus", "cone"])
def test_shape_crossings(benchmark, rays, name):
    shape = SHAPES[name]()
    lo, ld = shape.to_local(*rays)
    benchmark.extra_info["rays"] = N
    t, _, _ = benchmark.pedantic(shape.crossings, args=(lo, ld), rounds=3, iterations=1,
                                 warmup_rounds=1)
    assert t.shape[0] == N


def test_function_eval(benchmark):
    f = compile_function(Function(("x", "y", "z"), formula(BUMPY)))
    p = np.random.default_rng(1).uniform(-1, 1, size=(3, N))
    benchmark.extra_info["points"] = N
    out = benchmark.pedantic(f, args=(p[0], p[1], p[2]), rounds=5, iterations=1,
                             warmup_rounds=1)
    assert out.shape == (N,)


def test_function_compile(benchmark):
    tree = formula(BUMPY)
    benchmark(lambda: compile_function(Function(("x", "y", "z"), tree)))


def _intervals(n, b, seed):
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0, 10, size=(n, b)), axis=1)
    t[rng.random((n, b)) < 0.2] = np.inf
    t = np.sort(t, axis=1)
    return Intervals(t, rng.random(n) < 0.1, rng.normal(size=(n, b, 3)),
                     np.full((n, b), -1, np.int32), np.zeros((n, b, 3)),
                     rng.integers(0, 5, size=(n, b)).astype(np.int32))


@pytest.fixture(scope="module")
def interval_lists():
    return _intervals(N, 2, 2), _intervals(N, 4, 3)


@pytest.mark.parametrize("op", ["union", "intersection", "difference"])
def test_csg_combine(benchmark, interval_lists, op):
    a, b = interval_lists
    benchmark.extra_info["rays"] = N
    out = benchmark.pedantic(combine, args=(op, a, b), rounds=3, iterations=1,
                             warmup_rounds=1)
    assert out.t.shape[0] == N


# -- the compiled kernel on the same shapes (tracer/compiled, tracer/flat.py) ---------

@pytest.mark.parametrize("name", ["sphere", "box", "torus", "cone", "classic csg"])
def test_compiled_hit(benchmark, rays, name):
    """The compiled closest hit on the rays of ``test_shape_hit`` (compare the two means)."""
    from tracer import compiled
    from tracer.csg import Difference, Intersection, Union
    from tracer.flat import FlatPrimitives, split_flat

    kernels = compiled.load()
    assert kernels is not None, "build the kernels first: python -m tracer.compiled.build"
    if name == "classic csg":
        rods = [Cone(-1.5 * np.eye(3)[k], 0.4, 1.5 * np.eye(3)[k], 0.4) for k in range(3)]
        shape = Difference([Intersection([Box((-1, -1, -1), (1, 1, 1)), Sphere((0, 0, 0), 1.3)]),
                            Union(rods)])
    else:
        shape = SHAPES[name]()
    flat = FlatPrimitives(split_flat([shape])[0], kernels)
    o, d = rays
    benchmark.extra_info["rays"] = N
    h = benchmark.pedantic(flat.hit, args=(o, d, 1e-4, 1e7), rounds=3, iterations=1, warmup_rounds=1)
    assert np.isfinite(h.t).mean() > 0.1
