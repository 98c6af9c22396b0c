"""Interval lists along rays, for whole batches at once.

Along one ray a solid is a set of intervals of t where the ray is inside it.
We store that set by its boundaries: the sorted crossing parameters ``t``
(padded with +inf) and whether the ray is inside at t = -inf
(``inside_at_start``).  Each crossing toggles inside/outside, so

    intervals = [(-inf, t0), (t1, t2), ...]  if inside_at_start
              = [(t0, t1), (t2, t3), ...]    otherwise.

This makes ``inverse`` a flag flip, lets a plane be a half-line, and lets
union, intersection and difference work on any mix of them.  Every crossing
carries what shading needs later: the normal (outward for the primitive it
came from), the texture id and pattern point once resolved, and the id of the
leaf shape (for ``povc ray``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

INF = np.inf
# the leaf of a crossing where a solid's boundary has no surface (a disc's plane beyond its rim, an
# open lemon's cap): it turns inside and outside over but is never hit (GHOST in tracer/shapes/base.py)
GHOST_LEAF = -2


@dataclass
class Intervals:
    t: np.ndarray                # (N, B) sorted crossings, +inf padding
    inside_at_start: np.ndarray  # (N,) bool
    normal: np.ndarray           # (N, B, 3) in the caller's space
    texture: np.ndarray          # (N, B) int, -1 while no texture owns it
    ppoint: np.ndarray           # (N, B, 3) point in the texture owner's parent space
    leaf: np.ndarray             # (N, B) int, the shape that made the crossing

    @property
    def count(self) -> int:
        return self.t.shape[1]

    @classmethod
    def empty(cls, n: int) -> "Intervals":
        return cls(np.full((n, 0), INF), np.zeros(n, bool), np.zeros((n, 0, 3)),
                   np.zeros((n, 0), np.int32), np.zeros((n, 0, 3)), np.zeros((n, 0), np.int32))

    def take(self, rows) -> "Intervals":
        return Intervals(self.t[rows], self.inside_at_start[rows], self.normal[rows],
                         self.texture[rows], self.ppoint[rows], self.leaf[rows])

    def visible_t(self) -> np.ndarray:
        """``t`` with the crossings that have no surface (GHOST_LEAF) at +inf: what a ray can hit."""
        return np.where(self.leaf == GHOST_LEAF, INF, self.t)

    def inverted(self) -> "Intervals":
        return Intervals(self.t, ~self.inside_at_start, self.normal, self.texture, self.ppoint, self.leaf)

    def pairs(self, row: int):
        """The intervals of one ray as (enter, exit, enter_index, exit_index); for display."""
        ts = self.t[row]
        idx = [i for i in range(len(ts)) if np.isfinite(ts[i])]
        bounds = ([None] if self.inside_at_start[row] else []) + idx
        if len(bounds) % 2:
            bounds.append(None)
        out = []
        for a, b in zip(bounds[0::2], bounds[1::2]):
            out.append((-INF if a is None else ts[a], INF if b is None else ts[b], a, b))
        return out


def first_crossing(t: np.ndarray, tmin, tmax) -> tuple[np.ndarray, np.ndarray]:
    """Index and value of the first crossing in (tmin, tmax) per ray; inf where none."""
    if t.shape[1] == 0:
        n = t.shape[0]
        return np.zeros(n, np.intp), np.full(n, INF)
    tmin = np.asarray(tmin)[..., None] if np.ndim(tmin) else tmin
    tmax = np.asarray(tmax)[..., None] if np.ndim(tmax) else tmax
    valid = np.where((t > tmin) & (t < tmax), t, INF)
    k = np.argmin(valid, axis=1)
    return k, np.take_along_axis(valid, k[:, None], axis=1)[:, 0]


# -- set operations ----------------------------------------------------------

def _op(name, a, b):
    if name == "union":
        return a | b
    if name == "intersection":
        return a & b
    if name == "difference":
        return a & ~b
    raise ValueError(name)


def combine(op: str, a: Intervals, b: Intervals, tolerance: float = 0.0, *, keep_inner: bool = False) -> Intervals:
    """The set operation ``op`` ('union', 'intersection', 'difference') of two interval lists.

    All crossings of both operands are merged in order of t; the parity of
    each operand's crossings so far says whether the ray is inside it; the
    result's crossings are where op(inside A, inside B) changes.  Intervals
    (or gaps) shorter than ``tolerance`` are removed afterwards.

    ``keep_inner`` (a plain union's, as POV-Ray's keeps every member's crossing): the other
    crossings with a surface stay too, each twice at its t, so that they are hit but leave the
    parity, and so the inside, as it was (the pair of one leaf the sliver rule keeps).

    Rows where one operand is empty (no crossing, never inside: most rays miss most members of
    a large union) have their answer without the merge: the other operand's row as it is, or
    nothing (``_settled_rows``; with ``keep_inner`` too: a union with an empty side has no
    inner crossings); only the other rows are merged.
    """
    settled = _settled_rows(op, a, b, tolerance)
    if settled is None or (keep_inner and op != "union"):
        return _merged(op, a, b, tolerance, keep_inner)
    from_a, from_b, empty = settled
    rest = np.nonzero(~(from_a | from_b | empty))[0]
    merged = _merged(op, a.take(rest), b.take(rest), tolerance, keep_inner) if len(rest) else None
    counts = [merged.count if merged is not None else 0]
    for side, rows in ((a, from_a), (b, from_b)):
        if rows.any():
            counts.append(int(np.isfinite(side.t[rows]).sum(axis=1).max()))
    width = max(counts)
    out = _blank(len(a.t), width, a)
    for side, rows in ((a, from_a), (b, from_b)):
        if rows.any():
            rows = np.nonzero(rows)[0]
            _put(out, rows, side, rows, width)
    if merged is not None:
        _put(out, rest, merged, slice(None), width)
    return out


def _settled_rows(op, a, b, tolerance):
    """(rows whose answer is a's row, rows whose answer is b's, rows whose answer is empty), or
    None where no row is settled so.  An empty operand leaves a union or a difference the other's
    crossings, each of which then changes the result: the merge would keep them all, and drop
    only crossings closer than ``tolerance`` (rows with such a pair are left to the merge)."""
    a_empty = ~a.inside_at_start & _no_crossing(a.t)
    b_empty = ~b.inside_at_start & _no_crossing(b.t)
    if op == "union":
        from_a, from_b, empty = b_empty, a_empty & ~b_empty, np.zeros_like(a_empty)
    elif op == "difference":
        from_a, from_b, empty = b_empty & ~a_empty, np.zeros_like(a_empty), a_empty
    else:
        from_a, from_b, empty = np.zeros_like(a_empty), np.zeros_like(a_empty), a_empty | b_empty
    if tolerance > 0:
        from_a = from_a & ~_has_close_pair(a.t, tolerance)
        from_b = from_b & ~_has_close_pair(b.t, tolerance)
    if not (from_a.any() or from_b.any() or empty.any()):
        return None
    return from_a, from_b, empty


def _no_crossing(t):
    """Rows (N,) of sorted crossings (N, B) with no finite crossing."""
    return ~np.isfinite(t[:, 0]) if t.shape[1] else np.ones(len(t), bool)


def _has_close_pair(t, tolerance):
    """Rows (N,) with two consecutive finite crossings less than ``tolerance`` apart."""
    if t.shape[1] < 2:
        return np.zeros(len(t), bool)
    with np.errstate(invalid="ignore"):
        return (np.diff(t, axis=1) < tolerance).any(axis=1)


def _blank(n, width, like: Intervals) -> Intervals:
    """``n`` rows of ``width`` crossings, none of them there (t +inf), never inside (the
    fields' types those of ``like``)."""
    return Intervals(np.full((n, width), INF), np.zeros(n, bool), np.zeros((n, width, 3), like.normal.dtype),
                     np.full((n, width), -1, like.texture.dtype), np.zeros((n, width, 3), like.ppoint.dtype),
                     np.full((n, width), -1, like.leaf.dtype))


def _put(out: Intervals, rows, part: Intervals, source, width):
    """Rows ``source`` of ``part`` into rows ``rows`` of ``out`` (their first ``width`` crossings)."""
    k = min(width, part.count)
    out.t[rows, :k] = part.t[source, :k]
    out.inside_at_start[rows] = part.inside_at_start[source]
    out.normal[rows, :k] = part.normal[source, :k]
    out.texture[rows, :k] = part.texture[source, :k]
    out.ppoint[rows, :k] = part.ppoint[source, :k]
    out.leaf[rows, :k] = part.leaf[source, :k]


def _merged(op: str, a: Intervals, b: Intervals, tolerance: float, keep_inner: bool = False) -> Intervals:
    """``combine`` by merging every row's crossings."""
    n = a.t.shape[0]
    t = np.concatenate([a.t, b.t], axis=1)
    from_a = np.concatenate([np.ones(a.t.shape, bool), np.zeros(b.t.shape, bool)], axis=1)
    order = np.argsort(t, axis=1, kind="stable")
    t = np.take_along_axis(t, order, axis=1)
    from_a = np.take_along_axis(from_a, order, axis=1)
    finite = np.isfinite(t)
    in_a = a.inside_at_start[:, None] ^ (np.cumsum(from_a & finite, axis=1) % 2 == 1)
    in_b = b.inside_at_start[:, None] ^ (np.cumsum(~from_a & finite, axis=1) % 2 == 1)
    start = _op(op, a.inside_at_start, b.inside_at_start)
    state = _op(op, in_a, in_b)
    before = np.concatenate([start[:, None], state[:, :-1]], axis=1)
    keep = (state != before) & finite
    if tolerance > 0:
        leaf = np.take_along_axis(np.concatenate([a.leaf, b.leaf], axis=1), order, axis=1)
        keep = _drop_slivers(t, keep, tolerance, leaf)

    if keep_inner:
        leaf = np.take_along_axis(np.concatenate([a.leaf, b.leaf], axis=1), order, axis=1)
        return _with_inner(a, b, t, order, keep, finite & ~keep & (leaf != GHOST_LEAF), start)

    # one gather per field, straight from the operands to the kept slots
    width = int(keep.sum(axis=1).max()) if keep.size else 0
    slots = np.argsort(~keep, axis=1, kind="stable")[:, :width]
    return _gathered(a, b, np.take_along_axis(np.where(keep, t, INF), slots, axis=1),
                     np.take_along_axis(order, slots, axis=1), start)


def _gathered(a: Intervals, b: Intervals, t, source, start) -> Intervals:
    """The interval list of crossings ``t`` (N, W), each field gathered from the slot ``source``
    (N, W) of the operands' joined crossings (a's, then b's)."""
    n, width = t.shape
    flat = (np.arange(n)[:, None] * (a.t.shape[1] + b.t.shape[1]) + source).ravel()

    def gather(xa, xb):
        x = np.concatenate([xa, xb], axis=1)
        return x.reshape((-1,) + x.shape[2:])[flat].reshape((n, width) + x.shape[2:])

    return Intervals(t, start, gather(a.normal, b.normal), gather(a.texture, b.texture),
                     gather(a.ppoint, b.ppoint), gather(a.leaf, b.leaf))


def _with_inner(a, b, t, order, keep, inner, start) -> Intervals:
    """The crossings ``keep`` once and ``inner`` twice (N, M: of the merged, sorted crossings ``t``
    whose slots in the joined operands are ``order``), in order."""
    n, m = t.shape
    twice_t = np.repeat(t, 2, axis=1)                   # each crossing's two places side by side
    shown = np.empty((n, 2 * m), bool)
    shown[:, 0::2] = keep | inner
    shown[:, 1::2] = inner
    width = int(shown.sum(axis=1).max()) if shown.size else 0
    slots = np.argsort(~shown, axis=1, kind="stable")[:, :width]
    return _gathered(a, b, np.take_along_axis(np.where(shown, twice_t, INF), slots, axis=1),
                     np.take_along_axis(order, slots // 2, axis=1), start)


def _drop_slivers(t, keep, tolerance, leaf):
    """Remove pairs of consecutive kept crossings closer than ``tolerance``; not the two equal
    crossings of one leaf (a surface without volume's entering and leaving at once, or a union's
    inner surface)."""
    n, m = t.shape
    # Work on the kept crossings in order; a pair closer than tolerance cancels.
    rank = np.cumsum(keep, axis=1) - 1
    kt = np.full((n, m), INF)
    kl = np.full((n, m), -1)
    rows, cols = np.nonzero(keep)
    kt[rows, rank[rows, cols]] = t[rows, cols]
    kl[rows, rank[rows, cols]] = leaf[rows, cols]
    with np.errstate(invalid="ignore"):
        gap = np.diff(kt, axis=1)
    thin = (gap == 0) & (kl[:, 1:] == kl[:, :-1]) & (kl[:, 1:] >= 0)     # -1: no leaf recorded
    # nor one of such a pair with a neighbour (the other would be left alone, turning the parity over)
    paired = np.zeros((n, m), bool)
    paired[:, :-1] |= thin
    paired[:, 1:] |= thin
    close = (gap < tolerance) & ~thin & ~paired[:, :-1] & ~paired[:, 1:]
    # greedy: a crossing starts a cancelled pair when it is close to the next
    # and was not itself cancelled by the previous one
    drop = np.zeros((n, m), bool)
    prev = np.zeros(n, bool)
    if m > 1:
        for j in range(m - 1):      # loop over crossing slots, not rays
            c = close[:, j] & ~prev
            drop[:, j] |= c
            drop[:, j + 1] |= c
            prev = c
    out = keep.copy()
    out[rows, cols] = ~drop[rows, rank[rows, cols]]
    return out


def combine_all(op: str, operands: list[Intervals], tolerance: float = 0.0, *, keep_inner: bool = False) -> Intervals:
    """Fold a list of operands: union/intersection of all, or the first minus the rest."""
    result = operands[0]
    for other in operands[1:]:
        result = combine(op, result, other, tolerance, keep_inner=keep_inner)
    return result
