"""The irradiance cache: radiosity samples and their reuse, weighted as POV-Ray 3.7 weighs them.

A sample keeps its point, normal, the harmonic mean distance of what its rays met, the nearest
distance and the direction to it, its irradiance, its quality and its octree node. A point may
reuse a sample of its own bounce depth that POV-Ray's octree shows it (``octree.py``), whose error
(distance over the sample's radius plus twice the root of one minus the normals' cosine) is within
the error bound, and which does not lie well in front of it; the weights fall off linearly, or (samples seen directly, in the final image)
along POV-Ray's pseudo-sigmoid.
"""
from __future__ import annotations

import numpy as np

from . import octree
from ..kd_tree import kd_tree

IN_FRONT_LIMIT = -0.05          # how far in front of a point a sample may lie
NEAR = 1e-6                     # below this distance the direction to a sample is not taken
WEIGHT_EPSILON = 0.001          # lighter weights are dropped


FIELDS = (("point", 3), ("normal", 3), ("to_nearest", 3), ("nearest", 0), ("harmonic", 0), ("irradiance", 3),
          ("quality", 0), ("nodes", 4), ("centres", 3), ("sides", 0))
UNINDEXED = 64                  # samples added since the k-d trees were built, searched pair by pair


class SampleCache:
    """The samples of one bounce depth (``root``: the octree's root, shared by all depths).

    Samples are added one at a time as they are taken, so they are kept in arrays grown by
    doubling; the k-d trees of the older ones are rebuilt only when the newer ones outnumber
    UNINDEXED and a quarter of them."""

    def __init__(self, root: octree.Root | None = None):
        self.root = octree.Root() if root is None else root
        self._data = None
        self._count = 0
        self._groups = []               # k-d trees of the first ``_indexed`` samples
        self._indexed = 0

    def __len__(self):
        return self._count

    def add(self, point, normal, to_nearest, nearest, harmonic, irradiance, quality, nodes=None):
        """Adds samples (arrays of equal length), filed under octree ``nodes`` (N, 4) (None: seen
        everywhere). Distances, quality and irradiance are kept in single precision, as POV-Ray keeps them."""
        k = len(point)
        if not k:
            return
        if nodes is None:
            nodes = np.full((k, 4), -1, np.int64)
        single = lambda a: np.asarray(a, np.float32).astype(np.float64)
        centres, sides = octree.cells(np.maximum(nodes, 0))
        sides = np.where(nodes[:, 0] < 0, np.inf, sides)
        values = (point, normal, to_nearest, single(nearest), single(harmonic), single(irradiance), single(quality),
                  nodes, centres, sides)
        if self._data is None or self._count + k > len(self._data[0]):
            size = max(256, 2 * (self._count + k))
            grown = [np.zeros((size, width) if width else size, np.int64 if name == "nodes" else np.float64)
                     for name, width in FIELDS]
            if self._data is not None:
                for new, old in zip(grown, self._data):
                    new[:self._count] = old[:self._count]
            self._data = grown
        for array, value in zip(self._data, values):
            array[self._count:self._count + k] = value
        self._count += k

    def _samples(self):
        return [a[:self._count] for a in self._data]

    def _pairs(self, point, error_bound, start, stop):
        """Candidate (query, sample, distance) pairs: samples ``start`` to ``stop`` within reach."""
        sp, sh = self._data[0], self._data[4]
        if start == 0 and stop == self._count and self._count - self._indexed > max(UNINDEXED, self._indexed // 4):
            self._groups, self._indexed = _binned(sp[:self._count], sh[:self._count]), self._count
        widest = float(np.max(error_bound))
        out = []
        first = start
        if start < self._indexed:
            queries = kd_tree(point)
            for reach, members, tree in self._groups:
                pairs = queries.sparse_distance_matrix(tree, reach * widest, output_type="ndarray")
                if len(pairs):
                    s = members[pairs["j"]]
                    keep = (s >= start) & (s < stop)
                    out.append((pairs["i"].astype(np.int64)[keep], s[keep], pairs["v"][keep]))
            first = self._indexed
        if first < stop:
            # the newest samples, pair by pair
            delta = point[:, None, :] - sp[None, first:stop]
            dist = np.sqrt(np.einsum("ijk,ijk->ij", delta, delta))
            q, j = np.nonzero(dist < (sh[first:stop] * widest)[None, :])
            out.append((q, j + first, dist[q, j]))
        if not out:
            return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
        return tuple(np.concatenate(a) for a in zip(*out))

    def lookup(self, point, normal, error_bound, smooth: bool, start: int = 0, stop: int | None = None):
        """(irradiance (N, 3), weight (N,)): the samples (numbers ``start`` to ``stop``) points ``point`` with
        unit ``normal`` may reuse within ``error_bound`` (N,), averaged by weight (0 where none);
        ``smooth``: the final image's directly seen points, weighted by the pseudo-sigmoid."""
        n = len(point)
        total, weight = np.zeros((n, 3)), np.zeros(n)
        stop = self._count if stop is None else min(stop, self._count)
        if not self._count or not n or start >= stop:
            return total, weight
        sp, sn, st, snear, sh, si, sq, nodes, centres, sides = self._samples()
        q, s, dist = self._pairs(point, error_bound, start, stop)
        if len(q):
            # the quick tests first: within the sample's radius, normals near enough
            cos = np.einsum("ij,ij->i", normal[q], sn[s])
            near = (dist < sh[s] * error_bound[q]) & (2.0 * np.sqrt(np.abs(1.0 - cos)) < error_bound[q])
            q, s = q[near], s[near]
            root = np.zeros(4, np.int64) - 2 if self.root.node is None else np.array(self.root.node)
            shown = octree.seen(point[q], centres[s], sides[s], np.all(nodes[s] == root, axis=1))
            q, s = q[shown], s[shown]
            w, keep = _weights(point[q], normal[q], error_bound[q], sp[s], sn[s], st[s], snear[s], sh[s], smooth)
            q, s, w = q[keep], s[keep], w[keep] * sq[s[keep]]
            weight += np.bincount(q, w, n)
            for c in range(3):
                total[:, c] += np.bincount(q, w * si[s, c], n)
        some = weight > 0
        total[some] /= weight[some, None]
        return total, weight


def _binned(points, harmonic, offset=0):
    """The samples grouped by radius (powers of two): [(largest radius, sample numbers, k-d tree of
    their points)], so that each group is searched only as far as its own samples reach."""
    level = np.floor(np.log2(np.maximum(harmonic, 1e-300))).astype(np.int64)
    out = []
    for b in np.unique(level):
        members = np.nonzero(level == b)[0] + offset
        out.append((float(harmonic[members - offset].max()), members, kd_tree(points[members - offset])))
    return out


def _weights(p, n, bound, sp, sn, to_nearest, nearest, harmonic, smooth):
    """Weights and whether each (point, sample) pair counts."""
    delta = p - sp
    dist = np.sqrt(np.einsum("ij,ij->i", delta, delta))
    far = dist > NEAR
    unit = np.where(far[:, None], delta / np.where(far, dist, 1.0)[:, None], 0.0)
    radius = harmonic.copy()
    # the radius shrinks towards the nearest surface the sample's rays found
    cos = np.einsum("ij,ij->i", to_nearest, unit)
    toward = far & (cos > 0)
    radius[toward] = cos[toward] * nearest[toward] + (1.0 - cos[toward]) * harmonic[toward]
    keep = (dist < harmonic * bound) & (dist < radius * bound)
    error = dist / radius + 2.0 * np.sqrt(np.abs(1.0 - np.einsum("ij,ij->i", n, sn)))
    keep &= error < bound
    half = n + sn
    length = np.linalg.norm(half, axis=1)
    in_front = np.where(far & (length > 0), np.einsum("ij,ij->i", unit, half) / np.where(length > 0, length, 1.0), 1.0)
    keep &= in_front > IN_FRONT_LIMIT
    t = error / bound
    if smooth:
        w = np.where(t < 0.5, 1.0 - (2.0 * t) ** 2 / 2.0, (2.0 * (1.0 - t)) ** 2 / 2.0)
    else:
        w = 1.0 - t
    w = np.where(in_front <= 0, w * (1.0 - in_front / IN_FRONT_LIMIT), w)
    keep &= w > WEIGHT_EPSILON
    return w, keep
