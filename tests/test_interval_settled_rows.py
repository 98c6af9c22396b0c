"""combine() settles rows where one operand is empty without merging them (tracer.intervals):
the answer is the same as merging every row, field by field."""
import numpy as np
import pytest

from tracer.intervals import Intervals, _merged, _settled_rows, combine


def _operand(rng, n, width, empty_share):
    """Random interval lists of ``n`` rays, about ``empty_share`` of them empty (no crossing,
    never inside), the others with up to ``width`` crossings (some 1e-12 apart: slivers), each
    crossing with its own normal, texture, pattern point and leaf."""
    t = np.full((n, width), np.inf)
    start = rng.random(n) < 0.3
    for i in range(n):
        if rng.random() < empty_share:
            start[i] = False
            continue
        k = int(rng.integers(0, width + 1))
        row = np.sort(rng.uniform(-5, 5, k))
        if k >= 2 and rng.random() < 0.2:
            row[1] = row[0] + 1e-12
        t[i, :k] = np.sort(row)
    return Intervals(t, start, rng.normal(size=(n, width, 3)), rng.integers(-1, 9, (n, width)).astype(np.int32),
                     rng.normal(size=(n, width, 3)), rng.integers(0, 50, (n, width)).astype(np.int32))


def _same_crossings(x: Intervals, y: Intervals):
    assert x.count == y.count
    assert np.array_equal(x.t, y.t) and np.array_equal(x.inside_at_start, y.inside_at_start)
    real = np.isfinite(x.t)                 # what fills the padding is no crossing's
    for field in ("normal", "texture", "ppoint", "leaf"):
        assert np.array_equal(getattr(x, field)[real], getattr(y, field)[real]), field


@pytest.mark.parametrize("op", ["union", "intersection", "difference"])
@pytest.mark.parametrize("tolerance", [0.0, 1e-9])
@pytest.mark.parametrize("seed", range(4))
def test_settled_rows_give_what_merging_every_row_gives(op, tolerance, seed):
    rng = np.random.default_rng(seed)
    a, b = _operand(rng, 300, 4, 0.5), _operand(rng, 300, 6, 0.7)
    assert _settled_rows(op, a, b, tolerance) is not None      # the shortcut is taken
    _same_crossings(combine(op, a, b, tolerance), _merged(op, a, b, tolerance))


def test_rows_with_crossings_on_both_sides_are_merged():
    rng = np.random.default_rng(9)
    a, b = _operand(rng, 50, 4, 0.0), _operand(rng, 50, 4, 0.0)
    a.inside_at_start[:] = b.inside_at_start[:] = True       # none empty
    assert _settled_rows("union", a, b, 0.0) is None
    _same_crossings(combine("union", a, b), _merged("union", a, b, 0.0))
