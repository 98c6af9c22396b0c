"""The irradiance cache: radiosity samples and their reuse, weighted as POV-Ray 3.7 weighs them.

A sample keeps its point, normal, the harmonic mean distance of what its rays met, the nearest
distance and the direction to it, its irradiance, its quality and the pass it was taken in. A point
may reuse a sample of its own bounce depth that POV-Ray's octree shows it (``octree.py``), whose error (distance over the sample's radius plus
twice the root of one minus the normals' cosine) is within the error bound, and which does not lie
well in front of it; the weights fall off linearly, or (samples seen directly, in the final image)
along POV-Ray's pseudo-sigmoid.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from . import octree

IN_FRONT_LIMIT = -0.05          # how far in front of a point a sample may lie
NEAR = 1e-6                     # below this distance the direction to a sample is not taken
WEIGHT_EPSILON = 0.001          # lighter weights are dropped


class SampleCache:
    """The samples of one bounce depth (``root``: the octree's root, shared by all depths)."""

    def __init__(self, root: octree.Root | None = None):
        self.root = octree.Root() if root is None else root
        self._parts = []
        self._arrays = None
        self._full = None

    def __len__(self):
        return sum(len(p[0]) for p in self._parts)

    def add(self, point, normal, to_nearest, nearest, harmonic, irradiance, quality, nodes=None):
        """Adds samples (arrays of equal length), filed under octree ``nodes`` (N, 4) (None: seen
        everywhere). Distances, quality and irradiance are kept in single precision, as POV-Ray keeps them."""
        if len(point):
            if nodes is None:
                nodes = np.full((len(point), 4), -1, np.int64)
            single = lambda a: np.asarray(a, np.float32).astype(np.float64)
            centres, sides = octree.cells(np.maximum(nodes, 0))
            sides = np.where(nodes[:, 0] < 0, np.inf, sides)
            self._parts.append((point, normal, to_nearest, single(nearest), single(harmonic), single(irradiance),
                                single(quality), nodes, centres, sides))
            self._arrays = self._full = None

    def _samples(self):
        if self._arrays is None:
            self._arrays = [np.concatenate(a) for a in zip(*self._parts)]
        return self._arrays

    def lookup(self, point, normal, error_bound, smooth: bool, start: int = 0):
        """(irradiance (N, 3), weight (N,)): the samples (from number ``start`` on) points ``point`` with
        unit ``normal`` may reuse within ``error_bound`` (N,), averaged by weight (0 where none);
        ``smooth``: the final image's directly seen points, weighted by the pseudo-sigmoid."""
        n = len(point)
        total, weight = np.zeros((n, 3)), np.zeros(n)
        if not self._parts or not n or start >= len(self):
            return total, weight
        sp, sn, st, snear, sh, si, sq, nodes, centres, sides = self._samples()
        if start == 0:
            if self._full is None:
                self._full = _binned(sp, sh)
            groups = self._full
        else:
            groups = _binned(sp[start:], sh[start:], start)
        widest = float(np.max(error_bound))
        queries = cKDTree(point)
        for reach, members, tree in groups:
            pairs = queries.sparse_distance_matrix(tree, reach * widest, output_type="ndarray")
            if not len(pairs):
                continue
            q, s, dist = pairs["i"].astype(np.int64), members[pairs["j"]], pairs["v"]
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
        out.append((float(harmonic[members - offset].max()), members, cKDTree(points[members - offset])))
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
