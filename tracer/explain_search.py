"""An isosurface's root search, recorded piece by piece as the search itself works.

``Isosurface._find_root`` (the numpy integrator's search) keeps, per ray, a
stack of pieces (t_a, h(t_a), t_b, h(t_b), length) and hands its bookkeeping to
the compiled ``iso_advance``: each call pops pieces until one needs the
function at its midpoint (split), a piece shorter than the accuracy ends below
zero (the root), or the stack is empty.  ``searching`` listens there without
changing anything: before and after each call it reads the stacks, and the
entries between a ray's new stack height and its old one are exactly the
pieces that call popped, in order; the last one popped was split if the ray
now waits for a midpoint, the root if it is now found, and every other was
dropped, by the max_gradient bound or, when shorter than the accuracy, for
ending above zero.  What is left on a ray's stack when its search ends was
never looked at.  A robust isosurface's search (interval arithmetic, no
max_gradient) is heard at its range test instead, which every piece it pops
goes through; the halves of its halved pieces that it never popped were left
on its stack.

It also hears every function evaluation (``Isosurface.f``).  The rays are
``tracer.ray_tags`` arrays, so every piece and evaluation names its primary ray.
"""
from __future__ import annotations

import types
from contextlib import contextmanager

import numpy as np

from . import compiled
from .ray_tags import plain, ray_of
from .shapes import isosurface as isosurface_module

SPLIT, ROOT, BOUND, SHORT, UNSEARCHED, RANGE = range(6)
FATES = {SPLIT: "halved", ROOT: "the root: shorter than accuracy, ends below zero",
         BOUND: "dropped: h(a) + h(b) >= max_gradient |D| (b - a)",
         SHORT: "dropped: shorter than accuracy, ends above zero",
         UNSEARCHED: "never looked at: the search had stopped",
         RANGE: "dropped: the function's range over the piece excludes the threshold"}


class Listener:
    """Receives what the search did; a batch of pieces or evaluations at a time (override what you need).

    ``pieces(ray, search, piece, fate, length)``: the primary rays (K,), the search's number on each
    ray (K,: 0 for the first root looked for), the pieces (K, 5: t_a, h_a, t_b, h_b and the length the
    search keeps, its first piece's halved once a level; h is f - threshold, its sign flipped on searches
    that start inside, NaN for a robust search, which does not use it), their FATES codes (K,), and |D|.
    ``values(ray, points, value)``: function evaluations (f, not f - threshold) at object-space points.
    """

    def pieces(self, ray, search, piece, fate, length):
        pass

    def values(self, ray, points, value):
        pass


class _Advance:
    """The compiled kernels, with ``iso_advance`` read before and after each call."""

    def __init__(self, kernels, state):
        self._kernels, self._state = kernels, state

    def __getattr__(self, name):
        return getattr(self._kernels, name)

    def iso_advance(self, stack, sp, found, result, length, accuracy, max_gradient, robust,
                    pending, waiting, fm, verdict, out_rows, out_t, info):
        if robust:                              # heard at its range test instead (``searching``)
            self._kernels.iso_advance(stack, sp, found, result, length, accuracy, max_gradient, robust,
                                      pending, waiting, fm, verdict, out_rows, out_t, info)
            return
        height = sp + 2 * waiting               # each waiting ray's two halves go on first
        searching = found == 0
        self._kernels.iso_advance(stack, sp, found, result, length, accuracy, max_gradient, robust,
                                  pending, waiting, fm, verdict, out_rows, out_t, info)
        state = self._state
        popped = np.where(searching, height - sp, 0)
        for j in range(int(popped.max(initial=0))):
            rows = np.nonzero(popped > j)[0]
            at = height[rows] - 1 - j
            piece = stack[rows, at].copy()
            last = at == sp[rows]
            fate = np.where(piece[:, 4] < accuracy, SHORT, BOUND)
            fate[last & (waiting[rows] != 0)] = SPLIT
            fate[last & (found[rows] != 0)] = ROOT
            state.report(rows, piece, fate, length[rows])
        if int(info[0]) == 0:                   # every search ended: what was left was never looked at
            left = np.nonzero(sp > 0)[0]
            for j in range(int(sp.max(initial=0))):
                rows = left[sp[left] > j]
                state.report(rows, stack[rows, j].copy(), np.full(len(rows), UNSEARCHED), length[rows])


class _State:
    def __init__(self, listener):
        self.listener = listener
        self.rays = np.zeros(0, np.int64)       # the primary ray of each row of the search under way
        self.search = np.zeros(0, np.int64)     # and which of that ray's searches it is
        self.begun = np.zeros(0, np.int64)      # per primary ray: searches begun
        self.held = []                          # a robust search's pieces, until its roots are known
        self.span = np.zeros(0)                 # per row: the length of the search's first piece
        self.gradient_found = 0.0               # the steepest slope the searches measured (once the block ends)

    def begin(self, rays):
        if len(rays) and rays.max() >= len(self.begun):
            self.begun = np.concatenate([self.begun, np.zeros(rays.max() + 1 - len(self.begun), np.int64)])
        self.rays, self.search = rays, self.begun[rays].copy()
        self.begun[rays] += 1

    def report(self, rows, piece, fate, length):
        if len(rows):
            self.listener.pieces(self.rays[rows], self.search[rows], piece, fate, length)


def _robust_report(state, found, t, accuracy):
    """A robust search's pieces, once it ended: its leaf ending at the root it returned is the root, and
    the halves of pieces it halved that it never popped were left on its stack, never looked at."""
    popped = set()
    for rows, piece, fate, length in state.held:
        fate[found[rows] & (piece[:, 4] < accuracy) & (piece[:, 2] == t[rows])] = ROOT
        state.report(rows, piece, fate, length)
        popped.update(zip(rows.tolist(), piece[:, 0].tolist(), piece[:, 2].tolist()))
    for rows, piece, fate, length in state.held:
        halved = fate == SPLIT
        ta, tb, half = piece[halved, 0], piece[halved, 2], piece[halved, 4] / 2
        for a, b in ((ta, ta + half), (ta + half, tb)):
            left = np.array([(r, x, y) not in popped for r, x, y in zip(rows[halved].tolist(), a.tolist(), b.tolist())],
                            bool)
            if left.any():
                nan = np.full(int(left.sum()), np.nan)
                state.report(rows[halved][left], np.stack([a[left], nan, b[left], nan, half[left]], axis=1),
                             np.full(int(left.sum()), UNSEARCHED), length[halved][left])
    state.held = []


@contextmanager
def searching(iso, listener: Listener):
    """Inside the block, ``iso``'s searches on tagged rays report to ``listener``; the state it yields
    holds, once the block ends, the steepest slope they measured (the shape's own record is left as it was)."""
    state = _State(listener)
    own_f, own_root, own_range = iso.f, iso._find_root, iso._may_cross

    def f(p):
        value = own_f(plain(p))
        listener.values(ray_of(p), plain(p), value)
        return value

    def find_root(o, d, t1, t2, sign):
        state.begin(ray_of(o))
        state.span = plain(t2) - plain(t1)      # the first piece's length, as the search computes it
        found, t = own_root(o, d, t1, t2, sign)
        if state.held:
            _robust_report(state, found, t, iso.accuracy)
        return found, t

    def may_cross(o, d, ta, tb, sign):
        verdict = own_range(o, d, ta, tb, sign)
        rows = np.searchsorted(state.rays, ray_of(o))
        h = np.full(len(ta), np.nan)            # the range test does not use h at the ends
        # the search's own piece length: its first piece's, halved once a level (exactly, in binary)
        first = state.span[rows]
        with np.errstate(divide="ignore", invalid="ignore"):
            level = np.round(np.log2(first / (plain(tb) - plain(ta))))
        known = np.isfinite(level)
        length = np.where(known, first * 2.0 ** -np.where(known, level, 0), plain(tb) - plain(ta))
        piece = np.stack([plain(ta), h, plain(tb), h, length], axis=1)
        fate = np.where(piece[:, 4] < iso.accuracy, SHORT, np.where(verdict, SPLIT, RANGE))
        state.held.append((rows, piece, fate, np.linalg.norm(plain(d), axis=1)))
        return verdict

    module_compiled = isosurface_module.compiled
    isosurface_module.compiled = types.SimpleNamespace(get=lambda: _Advance(compiled.get(), state))
    iso.f, iso._find_root, iso._may_cross = f, find_root, may_cross
    before, iso.gradient_found = iso.gradient_found, 0.0
    try:
        yield state
    finally:
        isosurface_module.compiled = module_compiled
        del iso.f, iso._find_root, iso._may_cross
        state.gradient_found, iso.gradient_found = iso.gradient_found, before
