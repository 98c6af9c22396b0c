"""The height field's walk and normals (tracer/compiled/kernels/height_field.py, over arrays for the
batch path) against the numpy walk they replaced (tests/oracles/height_field.py)."""
import numpy as np
import pytest

from oracles.height_field import NumpyHeightField
from tracer.shapes.height_field import HeightField
from tracer.transform import Transform


def _field(**options):
    rng = np.random.default_rng(2)
    x, z = np.meshgrid(np.linspace(0, 6, 65), np.linspace(0, 6, 49))
    heights = (32768 + 20000 * np.sin(x) * np.cos(z) + rng.integers(0, 3000, x.shape)).astype(np.int64)
    return HeightField(heights, **options)


def _rays(n, seed):
    """Rays from above the field, mostly downwards, some along the axes of the grid."""
    rng = np.random.default_rng(seed)
    o = rng.uniform(-0.1, 1.1, (n, 3)) * (1, 0, 1) + (0, 2.0, 0)
    d = np.column_stack([rng.normal(0, 0.3, n), -np.ones(n), rng.normal(0, 0.3, n)])
    d[: n // 20, 2] = 0.0
    return o, d / np.linalg.norm(d, axis=1)[:, None]


@pytest.mark.parametrize("options", [{}, {"water_level": 0.4}])
def test_kernel_walk_equals_the_numpy_walk(options):
    """Both triangle hits of the first cell with any, bit for bit."""
    field = _field(**options)
    o, d = _rays(3000, seed=3)
    t, _, _ = field.crossings(o, d)
    want, _, _ = NumpyHeightField(field).crossings(o, d)
    assert np.isfinite(want[:, 0]).sum() > 500
    assert np.array_equal(t, want)


@pytest.mark.parametrize("smooth", [False, True])
def test_kernel_normals_equal_the_numpy_normals(smooth):
    """Flat and smooth normals at the hits, under a transform of the shape's own (smooth normals are
    blended in the parent's frame)."""
    field = _field(smooth=smooth)
    field.transform = Transform.rotate((10, 30, 0)).then(Transform.scale((2, 0.5, 1)))
    o, d = _rays(2000, seed=4)
    t, _, _ = field.crossings(o, d)
    hit = np.isfinite(t[:, 0])
    p = o[hit] + t[hit, 0, None] * d[hit]
    part = np.zeros(hit.sum(), np.int64)
    got, want = field.local_normal(p, part), NumpyHeightField(field).local_normal(p, part)
    assert hit.sum() > 500 and np.allclose(got, want, rtol=1e-12, atol=1e-9)


def test_walked_cells_are_the_numpy_walks_cells():
    """The cells the kernel's walk records for one ray are the ones the numpy walk tests, in order."""
    field = _field()
    o, d = np.array([-0.05, 1.5, 0.02]), np.array([0.8, -1.0, 0.55])
    cells, t = field.walked_cells(o, d)
    oracle = NumpyHeightField(field)
    seen, own = [], oracle._cell_hits

    def listening(go, gd, cx, cz, tmin, tmax):
        seen.extend(zip(cx.tolist(), cz.tolist()))
        return own(go, gd, cx, cz, tmin, tmax)

    oracle._cell_hits = listening
    want_t = oracle.crossings(o[None], d[None])[0][0, 0]
    assert len(cells) >= 2 and cells == seen and np.isfinite(t) and t == want_t
