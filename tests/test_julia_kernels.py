"""The julia fractal's kernels (tracer/shapes/julia.py) against the numpy search they replaced
(tests/oracles/julia.py): the same crossings, starts, normals and iteration counts."""
import numpy as np
import pytest

from oracles.julia import NumpyJulia
from tracer.shapes.julia import JuliaFractal

FRACTALS = {
    "quaternion sqr": dict(function="sqr"),
    "quaternion cube": dict(function="cube"),
    "hypercomplex sqr, sliced": dict(algebra="hypercomplex", slice=(0.2, 0.1, 0.0, 1.0), slice_distance=0.1),
}


def _fractal(name):
    return JuliaFractal((-0.083, 0.0, -0.83, -0.025), max_iteration=8, precision=15, **FRACTALS[name])


def _rays(n, seed):
    """Rays from around a camera at z = -3 towards points in the fractal's sphere, some from inside it."""
    rng = np.random.default_rng(seed)
    o = np.tile([0.0, 0.3, -3.0], (n, 1)) + rng.normal(0, 0.05, (n, 3))
    o[: n // 10] = rng.uniform(-0.3, 0.3, (n // 10, 3))
    return o, rng.uniform(-0.8, 0.8, (n, 3)) - o


@pytest.mark.parametrize("name", FRACTALS)
def test_kernel_search_equals_the_numpy_search(name):
    """Crossings to 1e-12 (numpy's vectorised log may differ from the C library's in the last bits),
    the same rays starting inside, and normals (from the hit point's fresh iteration) to 1e-9."""
    julia = _fractal(name)
    o, d = _rays(400, seed=4)
    t, start, _ = julia.crossings(o, d)
    want_t, want_start, want_normal = NumpyJulia(julia).search(o, d)
    hit = np.isfinite(want_t)
    assert hit.sum() > 100 and start.any()
    assert np.array_equal(np.isfinite(t[:, 0]), hit) and np.array_equal(start, want_start)
    assert np.allclose(t[hit, 0], want_t[hit], rtol=1e-12, atol=0)
    normal = julia.local_normal(o[hit] + t[hit, 0, None] * d[hit], np.zeros(hit.sum(), np.int64))
    unit = lambda v: v / np.linalg.norm(v, axis=1, keepdims=True)
    assert np.allclose(unit(normal), unit(want_normal[hit]), atol=1e-9)


@pytest.mark.parametrize("name", FRACTALS)
def test_escape_steps_and_search_iterations_equal_the_numpy_ones(name):
    """What the explain maps and the CSG point tests ask: each point's escape step, and the
    iterations one ray's search ran (every point iterated, to its escape or to max_iteration)."""
    julia = _fractal(name)
    rng = np.random.default_rng(5)
    p = rng.uniform(-1.2, 1.2, (500, 3))
    oracle = NumpyJulia(julia)
    _, want_steps, _ = oracle._iterate(p, np.zeros((len(p), 4, julia.iterations + 1)))
    steps = julia.escape_steps(p)
    assert np.array_equal(steps, want_steps) and (steps > julia.iterations).any()
    assert np.array_equal(julia.inside_points(p), steps > julia.iterations)
    o, d = _rays(12, seed=6)
    counts = julia.search_iterations(o, d)
    for k in range(len(o)):
        oracle.calls.clear()
        oracle.search(o[k:k + 1], d[k:k + 1])
        assert counts[k] == sum(int(c.sum()) for c in oracle.calls)
    assert counts.max() > 8
