"""Interval-list set operations against point-membership brute force."""
import numpy as np
import pytest

from tracer.intervals import Intervals, combine, first_crossing


def make(ts, start, leaf=0):
    """Intervals from per-ray lists of crossings (ragged), padded with inf, of one ``leaf``."""
    n = len(ts)
    width = max((len(t) for t in ts), default=0)
    t = np.full((n, width), np.inf)
    for i, row in enumerate(ts):
        t[i, :len(row)] = sorted(row)
    z = np.zeros((n, width), np.int32)
    return Intervals(t, np.asarray(start, bool), np.zeros((n, width, 3)), z - 1, np.zeros((n, width, 3)), z + leaf)


def inside(iv: Intervals, samples):
    """Membership of each sample t in each ray's set, by counting crossings before it."""
    before = (iv.t[:, None, :] < samples[None, :, None]).sum(axis=2)
    return iv.inside_at_start[:, None] ^ (before % 2 == 1)


def random_intervals(rng, n, max_pairs):
    ts, starts = [], []
    for _ in range(n):
        k = rng.integers(0, 2 * max_pairs + 1)
        ts.append(list(np.round(rng.uniform(-10, 10, k), 1)))
        starts.append(bool(rng.integers(0, 2)))
    return make(ts, starts)


OPS = {
    "union": lambda a, b: a | b,
    "intersection": lambda a, b: a & b,
    "difference": lambda a, b: a & ~b,
}


@pytest.mark.parametrize("op", sorted(OPS))
def test_combine_matches_point_membership(op):
    """Every sample point is inside the result exactly when op(inside A, inside B)."""
    rng = np.random.default_rng(1)
    a = random_intervals(rng, 300, 3)
    b = random_intervals(rng, 300, 3)
    samples = np.arange(-10.95, 11, 0.1)  # never on a crossing (crossings are at 0.1 steps)
    result = combine(op, a, b)
    np.testing.assert_array_equal(inside(result, samples), OPS[op](inside(a, samples), inside(b, samples)))


def test_result_can_be_non_contiguous():
    """A union of two disjoint intervals keeps both; B - A with B around A leaves two pieces."""
    a = make([[1, 2]], [False])
    b = make([[0, 5]], [False])
    assert combine("union", a, make([[3, 4]], [False])).pairs(0)[1][:2] == (3.0, 4.0)
    pieces = combine("difference", b, a).pairs(0)
    assert [(p[0], p[1]) for p in pieces] == [(0, 1), (2, 5)]


def test_identities():
    """A∪A = A, A∩A = A, A−A = ∅, A−∅ = A, A−B = A∩inverse(B)."""
    rng = np.random.default_rng(2)
    a = random_intervals(rng, 200, 3)
    b = random_intervals(rng, 200, 3)
    empty = make([[] for _ in range(200)], [False] * 200)
    s = np.arange(-10.95, 11, 0.1)
    ia = inside(a, s)
    assert np.array_equal(inside(combine("union", a, a), s), ia)
    assert np.array_equal(inside(combine("intersection", a, a), s), ia)
    assert not inside(combine("difference", a, a), s).any()
    assert np.array_equal(inside(combine("difference", a, empty), s), ia)
    assert np.array_equal(inside(combine("difference", a, b), s), inside(combine("intersection", a, b.inverted()), s))


def test_slivers_are_dropped():
    """Touching boxes in a union leave no zero-length gap; coincident faces in a difference leave no sliver."""
    touching = combine("union", make([[0, 1]], [False]), make([[1, 2]], [False], leaf=1), tolerance=1e-9)
    assert [(p[0], p[1]) for p in touching.pairs(0)] == [(0, 2)]
    flush = combine("difference", make([[0, 2]], [False]), make([[0, 1]], [False], leaf=1), tolerance=1e-9)
    assert [(p[0], p[1]) for p in flush.pairs(0)] == [(1, 2)]
    # one leaf entering and leaving at once is a surface without volume (a disc): kept
    thin = combine("union", make([[1, 1]], [False]), make([[3, 4]], [False], leaf=1), tolerance=1e-9)
    assert [(p[0], p[1]) for p in thin.pairs(0)] == [(1, 1), (3, 4)]


def test_first_crossing_respects_bounds():
    t = np.array([[-1.0, 0.5, 2.0], [np.inf, np.inf, np.inf]])
    k, v = first_crossing(t, 0.0, 10.0)
    assert v[0] == 0.5 and k[0] == 1 and np.isinf(v[1])
    _, v = first_crossing(t, 0.6, 1.5)
    assert np.isinf(v[0])
